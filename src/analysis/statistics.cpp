#include "analysis/statistics.h"

#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "analysis/diagnosis_json.h"
#include "analysis/json_values.h"

namespace tumbledock::analysis {
namespace {

using nlohmann::json;

/// The quantile levels reported for the peak wheel momentum.
constexpr double kQuantileLevels[] = {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 1.0};
/// Confidence of the feasible-fraction interval: 95%.
constexpr double kAlpha = 0.05;

}  // namespace

ProportionInterval ClopperPearson(long x, long n, double alpha) {
  ProportionInterval p;
  if (n <= 0) return p;
  p.estimate = static_cast<double>(x) / static_cast<double>(n);
  const double xd = static_cast<double>(x);
  const double nd = static_cast<double>(n);
  p.lower = x == 0 ? 0.0
                   : boost::math::quantile(boost::math::beta_distribution<double>(xd, nd - xd + 1.0),
                                           alpha / 2.0);
  p.upper = x == n ? 1.0
                   : boost::math::quantile(boost::math::beta_distribution<double>(xd + 1.0, nd - xd),
                                           1.0 - alpha / 2.0);
  return p;
}

double Quantile(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

void TwoPassCorrelation::AddToMeans(double x, double y) {
  ++n_;
  mean_x_ += x;
  mean_y_ += y;
}

void TwoPassCorrelation::EndMeans() {
  mean_x_ /= static_cast<double>(n_);
  mean_y_ /= static_cast<double>(n_);
}

void TwoPassCorrelation::AddDeviations(double x, double y) {
  sxx_ += (x - mean_x_) * (x - mean_x_);
  syy_ += (y - mean_y_) * (y - mean_y_);
  sxy_ += (x - mean_x_) * (y - mean_y_);
}

std::optional<double> TwoPassCorrelation::Value() const {
  if (n_ < 2 || sxx_ <= 0.0 || syy_ <= 0.0) return std::nullopt;
  return sxy_ / std::sqrt(sxx_ * syy_);
}

std::optional<double> Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n) return std::nullopt;
  TwoPassCorrelation c;
  for (std::size_t i = 0; i < n; ++i) c.AddToMeans(x[i], y[i]);
  c.EndMeans();
  for (std::size_t i = 0; i < n; ++i) c.AddDeviations(x[i], y[i]);
  return c.Value();
}

namespace {

/// Calls f(name, value) for each scalar component of a record's parameters ("name" or
/// "name[k]" for vectors), in the record's order.
template <typename F>
void ForEachComponent(const CaseRecord& r, F&& f) {
  for (const NamedValue& v : r.parameters) {
    for (std::size_t k = 0; k < v.value.size(); ++k) {
      f(v.value.size() == 1 ? v.name : v.name + "[" + std::to_string(k) + "]", v.value[k]);
    }
  }
}

}  // namespace

json Summarise(const std::vector<CaseRecord>& records, long planned) {
  return Summarise(RecordsOf(records), planned);
}

json Summarise(const RecordSource& records, long planned) {
  json counts = json::object();
  long n = 0;
  long feasible = 0;
  long captured = 0;
  long saturated = 0;
  std::vector<double> peaks;  // the one thing kept per case: 8 bytes
  // Worst so far: its ordering key and its line (a copy only when it changes).
  std::optional<std::tuple<double, bool, bool>> worst_key;
  std::string worst_line;
  // Why the cases that did not capture did not (sim/run_diagnosis.h reasons).
  std::map<std::string, long> reasons;
  long not_captured = 0;
  // Correlation of the peak with each varied component (cases with metrics, index order): the
  // means in this first pass, the deviations in a second one.
  std::map<std::string, TwoPassCorrelation> correlations;
  records([&](const CaseRecord& r) {
    ++n;
    if (!r.captured) {
      ++not_captured;
      ++reasons[r.status == "error"            ? std::string("error")
                : r.diagnosis_reason.empty()   ? std::string("unknown")
                                               : r.diagnosis_reason];
    }
    counts[r.status] = counts.value(r.status, 0L) + 1;
    if (r.Feasible()) ++feasible;
    if (r.captured) ++captured;
    if (r.saturated) ++saturated;
    if (r.has_metrics) {
      peaks.push_back(r.peak_wheel_momentum);
      // Worst: the largest peak; among equal peaks (saturated cases all sit at H_max) an
      // infeasible case before a feasible one, a missed capture before a capture; then the
      // lowest index.
      const auto key = std::make_tuple(r.peak_wheel_momentum, !r.Feasible(), !r.captured);
      if (!worst_key || key > *worst_key) {
        worst_key = key;
        worst_line = r.line;
      }
      ForEachComponent(r, [&](const std::string& name, double x) {
        correlations[name].AddToMeans(x, r.peak_wheel_momentum);
      });
    }
  });
  if (!correlations.empty()) {
    for (auto& [name, c] : correlations) c.EndMeans();
    records([&](const CaseRecord& r) {
      if (!r.has_metrics) return;
      ForEachComponent(r, [&](const std::string& name, double x) {
        correlations.at(name).AddDeviations(x, r.peak_wheel_momentum);
      });
    });
  }
  const ProportionInterval p = ClopperPearson(feasible, n, kAlpha);

  json quantiles = json::object();
  json mean = nullptr;
  if (!peaks.empty()) {
    std::vector<double> sorted = peaks;
    std::sort(sorted.begin(), sorted.end());
    for (double level : kQuantileLevels) {
      char key[16];
      std::snprintf(key, sizeof key, "p%02d", static_cast<int>(std::lround(level * 100)));
      quantiles[level == 1.0 ? std::string("p100") : std::string(key)] = Quantile(sorted, level);
    }
    double sum = 0.0;
    for (double v : peaks) sum += v;  // case-index order
    mean = sum / static_cast<double>(peaks.size());
  }

  json correlation = json::object();
  for (const auto& [name, c] : correlations) correlation[name] = ValueOrNull(c.Value());

  json worst_json = nullptr;
  if (worst_key) worst_json = json::parse(worst_line);

  return json{
      {"planned_cases", planned},
      {"finished_cases", n},
      {"status_counts", counts},
      {"captured", captured},
      {"saturated", saturated},
      {"feasible", feasible},
      {"feasible_fraction",
       {{"estimate", p.estimate}, {"lower_95", p.lower}, {"upper_95", p.upper},
        {"method", "Clopper-Pearson"}, {"definition", "captured and not saturated"}}},
      {"peak_wheel_momentum",
       {{"quantiles", quantiles}, {"mean", mean}, {"cases", static_cast<long>(peaks.size())},
        {"unit", "N·m·s"}}},
      {"worst_case", worst_json},
      {"not_captured", not_captured},
      {"reason_counts", ReasonCountsJson(reasons)},
      {"reason_text", ReasonShareText(reasons)},
      {"correlation_with_peak_wheel_momentum", correlation},
  };
}

}  // namespace tumbledock::analysis
