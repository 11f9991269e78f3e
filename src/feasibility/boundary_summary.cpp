#include "feasibility/boundary_summary.h"

#include <cmath>

#include "core/format.h"

namespace tumbledock::feasibility {
namespace {

std::string PointVerification(const boundary::BoundaryPoint& p, std::optional<bool>* verified) {
  if (p.checks.empty()) {
    *verified = std::nullopt;
    return p.HasRoot() ? "not checked independently" : "no root to check";
  }
  const boundary::PointCheck& last = p.checks.back();
  *verified = !last.counterexample;
  std::string text =
      last.counterexample
          ? FormatNumbers(
                "the independent search still finds a saturating member at %g deg/s: "
                "ω_crit is an upper bound",
                last.spin_deg_s)
          : FormatNumbers("the independent search finds no saturating member at %g deg/s",
                          last.spin_deg_s);
  if (p.Corrected()) {
    text += " (after " + std::to_string(p.uncorrected_roots.size()) + " correction(s))";
  }
  return text;
}

}  // namespace

BoundarySummary SummariseBoundary(const boundary::BoundaryRun& run,
                                  const boundary::BoundarySpec& spec) {
  BoundarySummary s;
  s.wheel_momentum_max = spec.wheel_momentum_max;
  int misalignment = -1;
  for (std::size_t k = 0; k < spec.coordinates.size(); ++k) {
    if (spec.coordinates[k].name == kMisalignmentCoordinate) misalignment = static_cast<int>(k);
  }
  s.misalignment_is_coordinate = misalignment >= 0;
  for (const boundary::BoundaryPoint& p : run.points) {
    BoundaryPointSummary b;
    b.index = p.index;
    b.label = "boundary point " + std::to_string(p.index);
    if (misalignment >= 0 && static_cast<std::size_t>(misalignment) < p.coordinates.size()) {
      b.misalignment_mm = p.coordinates[misalignment];
      b.label += FormatNumbers(" (misalignment_mm %g)", *b.misalignment_mm);
    }
    if (!p.error.empty()) {
      b.status = "error";
    } else {
      b.status = boundary::ToString(p.root.status);
      const bool censored = p.root.status == boundary::RootStatus::kBelowRange ||
                            p.root.status == boundary::RootStatus::kAboveRange;
      if ((p.HasRoot() || censored) && std::isfinite(p.root.root)) {
        b.critical_spin_deg_s = p.root.root;
      }
    }
    b.verification = PointVerification(p, &b.verified);
    s.points.push_back(b);
  }
  if (!run.verification_rounds.empty()) {
    const boundary::VerificationRound& v = run.Verification();
    s.fit_verification = "fit verification (round " + std::to_string(v.round) +
                         "): " + std::to_string(v.correct) + " of " + std::to_string(v.ran) +
                         " runs classified as the surface says";
  }
  return s;
}

}  // namespace tumbledock::feasibility
