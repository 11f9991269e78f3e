#pragma once
/// The one sentence at the top of a feasibility report: the verdict and its confidence, the
/// probability of success with its interval, the two main drivers, the cheapest remedy:
///
///   "Infeasible (normal confidence): P(success) = 0.42 [0.26, 0.59] over 24 Monte Carlo cases;
///    main drivers: debris_spin_deg_s (S_T 0.71), misalignment_mm (S_T 0.22); cheapest remedy:
///    a 0.13 N·m·s, 0.012 N·m wheel (now 0.1, 0.01)."
///
/// Without drivers: "drivers: not analysed (no sensitivity part)". The main drivers are the two
/// of largest total index S_T (ties: the given order).
#include <string>
#include <vector>

#include "feasibility/driver.h"
#include "feasibility/remedies.h"
#include "feasibility/requirements.h"
#include "feasibility/success_probability.h"

namespace tumbledock::feasibility {

inline constexpr std::size_t kMainDrivers = 2;

std::string VerdictSentence(Verdict verdict, bool low_confidence, const SuccessProbability& p,
                            const std::vector<Driver>& drivers, const Remedies& remedies);

}  // namespace tumbledock::feasibility
