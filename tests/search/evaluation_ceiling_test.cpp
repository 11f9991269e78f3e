// EvaluationCeiling (search/optimiser.h), the bound the run estimate (app/run_estimate.h) prints
// before a run: no configuration of the phases evaluates more than it, and with tolerances that
// never stop a phase early every phase spends its budget, so the ceiling is reached (it is the
// phases' sum, not a loose multiple). CRS2 is among them: NLopt's CRS2 overran its maxeval (53 of
// 50) until the wrapper enforced each NLopt phase's budget itself. Analytic objective: no
// simulation runs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "search/optimiser.h"

namespace tumbledock::search {
namespace {

// A rugged objective: no phase meets its tolerances before its budget is spent.
ObjectiveValue Rugged(const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += std::sin(7.0 * x[i] + i) * std::cos(3.0 * x[i]);
  ObjectiveValue v;
  v.value = s;
  return v;
}

struct Case {
  std::string global;
  std::string local;
  long screening;
  long budget;
  int starts;
  long warm;
  bool projection;
  bool random;
};

TEST(EvaluationCeiling, NoSearchEvaluatesMoreAndABudgetBoundSearchReachesIt) {
  const Case cases[] = {
      {"DIRECT_L", "BOBYQA", 0, 60, 2, 0, false, false},
      {"DIRECT_L", "BOBYQA", 16, 60, 2, 2, true, true},
      {"CRS2", "COBYLA", 8, 50, 3, 1, true, false},
      {"DIRECT", "none", 12, 40, 2, 0, false, true},
      {"DIRECT_L", "SBPLX", 32, 0, 2, 0, true, true},   // batch form: no global phase
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.global + "/" + c.local + " screening " + std::to_string(c.screening));
    OptimiseOptions o;
    o.settings.algorithm = c.global;
    o.settings.local_algorithm = c.local;
    o.settings.screening = c.screening;
    o.settings.max_evaluations = c.budget;
    o.settings.local_starts = c.starts;
    o.settings.local_evaluations = 25;
    o.settings.xtol_rel = 0.0;  // never converged: every phase ends at its budget
    o.settings.ftol_rel = 0.0;
    o.settings.random_comparison = c.random;
    o.maximise = true;
    o.seed = 7;
    for (long k = 0; k < c.warm; ++k) o.warm_starts.push_back({0.1 * k, -0.2, 0.3 * k});
    if (c.projection) {
      o.projections = {[](const std::vector<double>& x) -> std::optional<std::vector<double>> {
        return std::vector<double>{x[0], 0.25, x[2]};
      }};
    }
    Box box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};
    const OptimiseResult r = Optimise(Rugged, box, o);
    const long made = static_cast<long>(r.history.size() + r.random.size());
    const long ceiling = EvaluationCeiling(o.settings, c.warm, c.projection ? 1 : 0);
    EXPECT_LE(made, ceiling);

    // NLopt may end a global or local phase a few evaluations short of its budget (a DIRECT
    // sweep that would overrun it is not started), never more than a tenth of the ceiling.
    EXPECT_GE(made, 0.9 * static_cast<double>(ceiling)) << made << " of " << ceiling;
  }
}

TEST(EvaluationCeiling, IsThePhasesSum) {
  OptimiserSettings s;
  s.screening = 10;
  s.max_evaluations = 100;
  s.local_starts = 2;
  s.local_evaluations = 30;
  s.random_comparison = false;
  // warm 3 + screening 10 + global 100 + polishes 2·30.
  EXPECT_EQ(EvaluationCeiling(s, 3, 0), 3 + 10 + 100 + 60);
  // With 2 projections: the derived screening 10, 2 starts × 2 projections, the derived polish 30.
  EXPECT_EQ(EvaluationCeiling(s, 3, 2), 3 + 10 + 100 + 60 + 10 + 4 + 30);
  s.random_comparison = true;  // as many again
  EXPECT_EQ(EvaluationCeiling(s, 3, 0), 2 * (3 + 10 + 100 + 60));
  s.local_algorithm = "none";  // no polish of either kind
  s.random_comparison = false;
  EXPECT_EQ(EvaluationCeiling(s, 0, 2), 10 + 100 + 10 + 4);
}

}  // namespace
}  // namespace tumbledock::search
