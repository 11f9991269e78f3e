#pragma once
/// What the feasibility study keeps of its boundary part (boundary/boundary_study.h) for the
/// remedies (feasibility/remedies.h): per boundary point its misalignment and critical spin
/// ω_crit (the spin at which the worst case over the search set first demands H_max) and the
/// boundary's own independent check of that point. The boundary's runs are not evidence of the
/// mission's demand (feasibility/evidence.h); its points are what it measured.
#include <optional>
#include <string>
#include <vector>

#include "boundary/boundary_study.h"

namespace tumbledock::feasibility {

/// The boundary coordinate the misalignment tolerance is read from [mm].
inline constexpr char kMisalignmentCoordinate[] = "misalignment_mm";

struct BoundaryPointSummary {
  long index = 0;
  std::string label;                      ///< "boundary point 3 (misalignment_mm 1.5)"
  std::optional<double> misalignment_mm;  ///< none: not a coordinate of the boundary
  /// ω_crit [deg/s]: the root; for a censored point the range end (below_range: ω_crit ≤ it,
  /// above_range: ω_crit > it); none for a point without either (an error, non-finite f).
  std::optional<double> critical_spin_deg_s;
  std::string status;  ///< boundary::RootStatus name, or "error"
  /// The independent check (boundary_study.h): true when the last one found no saturating
  /// member, false when it still did (ω_crit is then an upper bound), none when not checked.
  std::optional<bool> verified;
  std::string verification;  ///< that outcome in words
};

struct BoundarySummary {
  bool misalignment_is_coordinate = false;
  std::vector<BoundaryPointSummary> points;  ///< in the run's order
  double wheel_momentum_max = 0.0;           ///< H_max the boundary is for [N·m·s]
  std::string fit_verification;              ///< the last verification round in words
};

BoundarySummary SummariseBoundary(const boundary::BoundaryRun& run,
                                  const boundary::BoundarySpec& spec);

}  // namespace tumbledock::feasibility
