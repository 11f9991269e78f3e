#pragma once
/// Spins about a principal axis: the worst-case search's derived points (search/optimiser.h).
///
/// A rigid body spinning about a principal axis keeps spinning about it (Euler's equations: the
/// gyroscopic term w × I·w vanishes), so its motion — and with it the chaser's whole task — is
/// the same for every inertia that has this axis principal. A spin off the axis precesses, and
/// for a body far from spherical the precession changes the task a lot within a small angle
/// (measured, boundary-cylinder: spin 8.6 deg/s at 1.5 mm, k = 0.5, a 1.5° axial tilt of a
/// transverse spin lowers the peak demand from 1.017 to 0.936 N·m·s). The worst spins of a
/// non-spherical debris therefore often lie on these directions — for an axisymmetric one on the
/// whole transverse plane or the axis, for a triaxial one on its three axes (either sense) — a
/// set of measure zero that a space-filling sample never hits and a polish from a nearby point
/// leaves. The search screens its sample again with the spin direction projected onto each
/// eigenspace of the debris inertia, adds the projections of its best points, and polishes along
/// the best of them.
#include <optional>
#include <vector>

#include "core/eigen_types.h"
#include "search/optimiser.h"
#include "search/search_settings.h"
#include "scenario/simulation_spec.h"

namespace tumbledock::search {

/// `direction` (any length > 0) projected onto eigenspace `group` of `inertia` — the principal
/// moments in ascending order, equal ones (within 1e-6 relative) forming one eigenspace — at unit
/// length. None when there is no such group, it spans all of space (a spherical inertia), the
/// direction has no component in it, or already lies in it (within 1e-9).
std::optional<Vector3d> PrincipalDirection(const Matrix3d& inertia, const Vector3d& direction,
                                           int group);

/// The worst-case search's projections (OptimiseOptions::projections): for group g = 0, 1, 2,
/// x ↦ x with its debris_spin_direction coordinates replaced by PrincipalDirection(I_D at x,
/// spin direction at x, g) (the set may vary I_D). Empty when the set does not search the spin
/// direction. The functions refer to `base` and `set`: valid while they are.
std::vector<OptimiseOptions::Projection> PrincipalSpinProjections(const scenario::SimulationSpec& base,
                                                                  const search::UncertainSet& set);

}  // namespace tumbledock::search
