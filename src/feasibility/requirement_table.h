#pragma once
/// The requirement table of a feasibility study computed from its body of evidence
/// (feasibility/evidence.h, rules in feasibility/requirements.h):
///   wheel_momentum, wheel_torque, thrust_per_axis, delta_v: the largest demand of the records
///       that capture (a quantity a record does not know, e.g. a search point's thrust, is not
///       observed);
///   capture_time: the latest capture of the capturing records, unbounded (not_met) as soon as
///       one record did not capture.
/// Every row carries the same NonCaptureSummary of the records that did not capture.
/// Records are observed in the given order; among equal demands the first sets the row.
#include <optional>
#include <vector>

#include "feasibility/evidence.h"
#include "feasibility/requirements.h"

namespace tumbledock::feasibility {

/// What the mission has (none: not constrained) [N·m·s, N·m, N, s, m/s].
struct Capacities {
  std::optional<double> wheel_momentum, wheel_torque, thrust_per_axis, capture_time, delta_v;
  bool box_envelope = false;  ///< the wheel momentum is max_i |h_w,i| (else |h_w|)
};

struct RequirementTable {
  std::vector<Requirement> rows;  ///< wheel_momentum, wheel_torque, thrust_per_axis,
                                  ///< capture_time, delta_v (in this order)
  NonCaptureSummary not_captured;
  long records = 0;
  long captured = 0;
};

RequirementTable BuildRequirementTable(const std::vector<EvidenceRecord>& evidence,
                                       const Capacities& capacities);

}  // namespace tumbledock::feasibility
