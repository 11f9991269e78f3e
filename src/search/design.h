#pragma once
/// The `design` study: choose R = diag(R̃·I3, R_F·I3) to make the worst case least bad,
///   min over (R̃, R_F) in bounds of  F(R) = max over the uncertain set of peak demanded |h_w|
///                                         + penalty · [worst case not captured within T_lim],
/// a min–max whose inner problem is FindWorstCase (envelope lifted, search/worst_case.h).
/// Steps: (1) the design curve — the inner worst case on a log grid of R̃ (R_F at the geometric
/// middle of its bounds), each inner search warm-started from the previous grid point's worst
/// point; (2) a local polish of (log10 R̃, log10 R_F) from the best grid point (BOBYQA; COBYLA in
/// 1-D), one start, so each inner search can be warm-started from the last worst point and still
/// be deterministic. The inner searches use all threads (their polish starts run in parallel).
#include <functional>
#include <vector>

#include "search/worst_case.h"

namespace tumbledock::search {

struct DesignPoint {
  double R_wheel = 0.0;   ///< R̃ [-]
  double R_thrust = 0.0;  ///< R_F [-]
  double objective = 0.0; ///< worst peak + penalty [N·m·s]
  bool captured_in_time = false;  ///< the worst point captured within the time limit
  WorstCaseResult worst;
};

struct DesignResult {
  double best_R_wheel = 0.0;
  double best_R_thrust = 0.0;
  DesignPoint best;
  std::vector<DesignPoint> curve;   ///< the grid over R̃, in grid order
  std::vector<DesignPoint> outer;   ///< the polish's design points, in evaluation order
  long simulations = 0;             ///< every inner evaluation
  std::string stop_reason;          ///< of the outer polish
  double wall_time = 0.0;           ///< [s]
};

/// `progress` receives every inner evaluation with detail.design = {R_wheel, R_thrust}.
DesignResult OptimiseDesign(const scenario::SimulationSpec& base, const UncertainSet& set,
                            const search::DesignSpec& design, const WorstCaseSettings& inner,
                            std::uint64_t seed, int threads, const Progress& progress = {});

}  // namespace tumbledock::search
