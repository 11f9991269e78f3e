#pragma once
/// Campaign statistics, computed from the records in case-index order (never from a
/// thread-order reduction, so they do not change with the thread count):
///  - counts by status;
///  - feasible fraction p̂ = x/n (feasible: captured and not saturated) with the Clopper–Pearson
///    95% interval [B⁻¹(α/2; x, n−x+1), B⁻¹(1−α/2; x+1, n−x)] (B⁻¹ Boost.Math's beta quantile;
///    0 when x = 0, 1 when x = n);
///  - quantiles of the peak wheel momentum (linear interpolation between order statistics,
///    Hyndman–Fan type 7) over the cases that produced metrics;
///  - the worst case (largest peak wheel momentum; among equal peaks an infeasible case, then a
///    missed capture, then the lowest index);
///  - per varied parameter component, Pearson's correlation of the peak momentum with it
///    (null when either has zero variance).
///  - the cases that did not capture counted by their diagnosis reason (reason_counts, with the
///    fraction of the non-capturing cases; "error" for a case that threw, "unknown" for a
///    record without a diagnosis) and the sentence reason_text (analysis/diagnosis_json.h).
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "analysis/campaign.h"

namespace tumbledock::analysis {

struct ProportionInterval {
  double estimate = 0.0;
  double lower = 0.0;
  double upper = 1.0;
};
/// Clopper–Pearson interval of x successes in n trials at confidence 1 − alpha.
ProportionInterval ClopperPearson(long successes, long trials, double alpha = 0.05);

/// Type-7 quantile of sorted values (p in [0, 1]); requires !sorted.empty().
double Quantile(const std::vector<double>& sorted, double p);

/// Pearson's correlation r = Σ(x−x̄)(y−ȳ) / √(Σ(x−x̄)²·Σ(y−ȳ)²) of pairs seen twice in the same
/// order: first for the means (AddToMeans, then EndMeans), then for the deviations. Two passes
/// instead of one running update, so that a journal read twice gives the numbers the pairs in
/// memory give (Correlation below is this class), bit for bit.
class TwoPassCorrelation {
 public:
  void AddToMeans(double x, double y);
  void EndMeans();
  void AddDeviations(double x, double y);
  /// nullopt when fewer than 2 pairs or a variance is zero.
  std::optional<double> Value() const;

 private:
  long n_ = 0;
  double mean_x_ = 0.0, mean_y_ = 0.0;
  double sxx_ = 0.0, syy_ = 0.0, sxy_ = 0.0;
};

/// Pearson correlation; nullopt when n < 2 or a variance is zero.
std::optional<double> Correlation(const std::vector<double>& x, const std::vector<double>& y);

/// The `summary` object of a campaign report (schemas/report.schema.json). The records are read
/// twice (the correlations' means, then their deviations); what is kept per case is its peak
/// wheel momentum (8 bytes: the quantiles sort them), so memory is flat for a streamed source.
nlohmann::json Summarise(const RecordSource& records_by_index, long planned_cases);
/// The same of records in memory.
nlohmann::json Summarise(const std::vector<CaseRecord>& records_by_index, long planned_cases);

}  // namespace tumbledock::analysis
