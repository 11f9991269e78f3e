#pragma once
/// The OpenTURNS side of analysis/unit_model.h: the model as an OT::Function. Included by the
/// .cpp files that drive OpenTURNS only (its headers are heavy and its types stay out of ours).
#include <openturns/Distribution.hxx>
#include <openturns/Function.hxx>

#include "analysis/unit_model.h"

namespace tumbledock::analysis {

/// The model as an OT::Function of the input space's coordinates; `counter` and `options` must
/// outlive it (every copy OpenTURNS makes refers to them).
OT::Function ToOpenTurnsFunction(const UnitModel& model, InputSpace space,
                                 const ModelRunOptions* options, ModelCounter* counter);

/// The input space's distribution: D independent Uniform(0, 1) or standard normals.
OT::Distribution InputDistribution(InputSpace space, int dimensions);

/// Seeds OpenTURNS' (global) random generator from a study seed.
void SeedOpenTurns(std::uint64_t seed);

}  // namespace tumbledock::analysis
