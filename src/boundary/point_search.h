#pragma once
/// One boundary point: the root of f_z(ω) = max_s peak_demanded(ω, z, s) − H_max along the spin,
/// its independent check and, after a counterexample, its correction (boundary_study.h says what
/// each means; docs/boundary.md §1 and §3 why).
#include <cstdint>
#include <vector>

#include "boundary/boundary_study.h"

namespace tumbledock::boundary {

/// Distinct worst points (search coordinates) a point's inner searches are warm-started from.
inline constexpr std::size_t kSpinWarmStarts = 3;

/// The most simulations of one point: its root search (every spin an inner search) and its
/// check, again for every correction.
long PointSimulationCeiling(const BoundaryJob& study);
/// The most simulations of one independent search (a check, or a verification case).
long IndependentSearchCeiling(const BoundaryJob& study);

/// Runs the root search of point `p` (its coordinates set) over `settings`, each inner search
/// warm-started from the worst points of p's earlier spins and from `extra_warm`. Appends to
/// p.evaluations and p.simulations; sets p.root.
void SearchRoot(const BoundaryJob& study, const RootSettings& settings,
                const std::vector<std::vector<double>>& extra_warm, BoundaryPoint* p);

/// Checks point `p` (with a root) by the independent search at inside_factor·ω_crit, warm-started
/// from `neighbour_worst` (the neighbours' worst points); after a counterexample searches the
/// root again below the checked spin and checks again, at most max_corrections times. `seed`
/// keys the checks' samples (one per point: they share no point with the inner search).
void CheckAndCorrect(const BoundaryJob& study, const std::vector<std::vector<double>>& neighbour_worst,
                     std::uint64_t seed, BoundaryPoint* p);

/// The worst point of p's search nearest its boundary: the worst point at the lowest saturating
/// spin evaluated (else at the highest spin evaluated); empty when p has no evaluation.
std::vector<double> WorstPointNearRoot(const BoundaryPoint& p);

/// Indices of the boundary points nearest coordinates z, scaled to [0, 1] per coordinate (a grid
/// point's grid neighbours), point `exclude` left out: up to 2·D of them, nearest first, ties by
/// index.
std::vector<long> Neighbours(const boundary::BoundarySpec& b, const std::vector<BoundaryPoint>& points,
                             const std::vector<double>& z, long exclude = -1);

/// WorstPointNearRoot of each of the Neighbours of z (those with an evaluation), nearest first:
/// the warm starts a check at z takes from the points around it.
std::vector<std::vector<double>> NeighbourWorstPoints(const boundary::BoundarySpec& b,
                                                      const std::vector<BoundaryPoint>& points,
                                                      const std::vector<double>& z,
                                                      long exclude = -1);

/// A 64-bit seed for stream (a, b) of the study seed (SplitMix64 finaliser): distinct streams
/// give unrelated Sobol shifts.
std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b);

}  // namespace tumbledock::boundary
