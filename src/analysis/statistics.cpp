#include "analysis/statistics.h"

#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <cmath>
#include <map>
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

std::optional<double> Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n) return std::nullopt;
  double mx = 0.0;
  double my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return std::nullopt;
  return sxy / std::sqrt(sxx * syy);
}

json Summarise(const std::vector<CaseRecord>& records, long planned) {
  json counts = json::object();
  long feasible = 0;
  long captured = 0;
  long saturated = 0;
  std::vector<double> peaks;
  const CaseRecord* worst = nullptr;
  // Why the cases that did not capture did not (sim/run_diagnosis.h reasons).
  std::map<std::string, long> reasons;
  long not_captured = 0;
  for (const CaseRecord& r : records) {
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
      auto key = [](const CaseRecord& c) {
        return std::make_tuple(c.peak_wheel_momentum, !c.Feasible(), !c.captured);
      };
      if (worst == nullptr || key(r) > key(*worst)) worst = &r;
    }
  }
  const long n = static_cast<long>(records.size());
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

  // Correlation of the peak with each varied component (cases with metrics, index order).
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> columns;
  for (const CaseRecord& r : records) {
    if (!r.has_metrics) continue;
    for (const NamedValue& v : r.parameters) {
      for (std::size_t k = 0; k < v.value.size(); ++k) {
        const std::string name =
            v.value.size() == 1 ? v.name : v.name + "[" + std::to_string(k) + "]";
        columns[name].first.push_back(v.value[k]);
        columns[name].second.push_back(r.peak_wheel_momentum);
      }
    }
  }
  json correlation = json::object();
  for (const auto& [name, xy] : columns) {
    const std::optional<double> c = Correlation(xy.first, xy.second);
    correlation[name] = ValueOrNull(c);
  }

  json worst_json = nullptr;
  if (worst != nullptr) worst_json = json::parse(worst->line);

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
