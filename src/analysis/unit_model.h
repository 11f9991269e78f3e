#pragma once
/// A model of the unit cube, y = f(u) for u ∈ [0, 1)^D, as OpenTURNS sees it: an OT::Function
/// whose every batch (OT::Sample) is one batch of the evaluation engine (engine/batch.h), so the
/// probabilistic kinds (analysis/reliability.h, analysis/sensitivity.h) run their simulations on
/// the same threads as a campaign, and their numbers do not depend on the thread count (slot i of
/// a batch is written by evaluation i only; OpenTURNS' own random generator is used on the
/// calling thread only, seeded from the study seed).
///
/// The input space OpenTURNS samples is either the unit cube itself (kUniform: OT::Uniform(0, 1)
/// marginals) or the standard normal space (kStandardNormal: u_j = Φ(z_j)), where subset simulation
/// and importance sampling work; both carry exactly the campaign's distributions
/// (analysis/sampling.h ParametersAtUnitPoint maps u to the case's values).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/progress.h"

namespace tumbledock::analysis {

/// Evaluates the model at unit point u: the values of its outputs (in a fixed order). Called
/// concurrently from the engine's threads: must not share mutable state. A numerical failure is a
/// value the caller chooses (e.g. a failed run counted as exceeding the threshold), never a throw;
/// an exception is a bug and is rethrown after the batch.
using UnitFunction = std::function<std::vector<double>(const std::vector<double>& u)>;

struct UnitModel {
  std::vector<std::string> inputs;   ///< a name per coordinate of u (UnitCoordinateNames)
  std::vector<std::string> outputs;  ///< a name per output
  UnitFunction evaluate;
};

enum class InputSpace { kUniform, kStandardNormal };

/// How the model's batches run.
struct ModelRunOptions {
  int threads = 1;
  engine::ProgressObserver progress;  ///< one event per finished evaluation (empty: quiet)
  std::string stage;                  ///< shown with the progress ("level 2", "crude")
  long planned = 0;                   ///< evaluations planned in total (0: unknown)
};

/// Counts what the model evaluated (across every OT::Function copy made from it).
struct ModelCounter {
  long evaluations = 0;
};

/// u clamped into (0, 1), so the maps of analysis/sampling.h (Φ⁻¹ of a normal parameter) stay
/// finite at a sample on the cube's face.
double InsideUnit(double u);
/// u = Φ(z), inside (0, 1) as InsideUnit.
double UnitFromStandardNormal(double z);

}  // namespace tumbledock::analysis
