// Kinds reliability and sensitivity (app/run_job.h): the study's base simulation, limits lifted
// (scenario/run_quantity.h: peaks are demands), as a model of the unit cube of its uncertainty
// (analysis/unit_model.h), handed to the OpenTURNS estimators of analysis/.
#include <limits>

#include "analysis/sampling.h"
#include "app/run_job.h"
#include "scenario/case_parameters.h"
#include "scenario/run_quantity.h"

namespace tumbledock::app {
namespace {

/// One closed-loop run per unit point: the uncertainty's values applied to the lifted base
/// simulation, each output read from its metrics. A case the model cannot take (a parameter
/// value out of its domain) or a numerical failure has no value (NaN), which each estimator
/// treats as its file says.
analysis::UnitModel ModelOf(const study::ProbabilisticJob& job,
                            const std::vector<scenario::RunQuantity>& outputs) {
  analysis::UnitModel model;
  model.inputs = analysis::UnitCoordinateNames(job.uncertainty);
  for (scenario::RunQuantity q : outputs) model.outputs.push_back(scenario::ToString(q));
  model.evaluate = [lifted = scenario::WithLimitsLifted(job.simulation),
                    uncertainty = job.uncertainty, outputs,
                    follows = job.assumed_misalignment_follows_true](const std::vector<double>& u) {
    std::vector<double> y(outputs.size(), std::numeric_limits<double>::quiet_NaN());
    try {
      const scenario::CaseOutcome o =
          scenario::RunCaseAt(lifted, analysis::ParametersAtUnitPoint(uncertainty, u), follows);
      for (std::size_t k = 0; k < outputs.size(); ++k) {
        y[k] = scenario::QuantityOf(o.metrics, outputs[k], lifted);
      }
    } catch (const std::invalid_argument&) {
      // A value the model cannot take (scenario/case_parameters.h): no value, like a failed run.
    }
    return y;
  };
  return model;
}

analysis::ModelRunOptions Options(const RunContext& c) {
  analysis::ModelRunOptions o;
  o.threads = c.threads;
  o.progress = c.progress;
  return o;
}

}  // namespace

analysis::ReliabilityResult Run(const study::ReliabilityJob& job, const RunContext& c) {
  engine::Note(c.progress, std::string("subset simulation of P(") +
                               scenario::ToString(job.reliability.quantity) + " > " +
                               std::to_string(job.reliability.threshold) + "), " +
                               std::to_string(job.reliability.settings.samples_per_level) +
                               " runs per level");
  return analysis::EstimateExceedanceProbability(ModelOf(job, {job.reliability.quantity}),
                                                 job.reliability.threshold,
                                                 job.reliability.settings, job.seed, Options(c));
}

analysis::SensitivityResult Run(const study::SensitivityJob& job, const RunContext& c) {
  const long d = static_cast<long>(analysis::UnitCoordinateNames(job.uncertainty).size());
  engine::Note(c.progress, "Sobol' design of " +
                               std::to_string(job.sensitivity.settings.base_samples * (d + 2)) +
                               " runs (" + std::to_string(d) + " uncertain coordinates)");
  return analysis::EstimateSobolIndices(ModelOf(job, job.sensitivity.outputs),
                                        job.sensitivity.settings, job.seed, Options(c));
}

}  // namespace tumbledock::app
