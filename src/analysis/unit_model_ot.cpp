#include "analysis/unit_model_ot.h"

#include <openturns/ComposedDistribution.hxx>
#include <openturns/EvaluationImplementation.hxx>
#include <openturns/Normal.hxx>
#include <openturns/RandomGenerator.hxx>
#include <openturns/Uniform.hxx>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <memory>

#include "core/error.h"
#include "engine/batch.h"

namespace tumbledock::analysis {
namespace {

OT::Description Names(const std::vector<std::string>& names) {
  OT::Description d(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) d[i] = names[i];
  return d;
}

/// One OT::Sample = one engine batch; OpenTURNS copies evaluations freely, so the state shared by
/// the copies (the model, the options, the counter) is held by pointer.
class EngineEvaluation : public OT::EvaluationImplementation {
 public:
  EngineEvaluation(std::shared_ptr<const UnitModel> model, InputSpace space,
                   const ModelRunOptions* options, ModelCounter* counter)
      : model_(std::move(model)), space_(space), options_(options), counter_(counter) {
    setInputDescription(Names(model_->inputs));
    setOutputDescription(Names(model_->outputs));
  }
  EngineEvaluation* clone() const override { return new EngineEvaluation(*this); }
  OT::UnsignedInteger getInputDimension() const override { return model_->inputs.size(); }
  OT::UnsignedInteger getOutputDimension() const override { return model_->outputs.size(); }

  OT::Point operator()(const OT::Point& x) const override {
    return (*this)(OT::Sample(1, x))[0];
  }

  OT::Sample operator()(const OT::Sample& x) const override {
    const long n = static_cast<long>(x.getSize());
    const std::size_t d = model_->inputs.size();
    const std::size_t m = model_->outputs.size();
    TUMBLEDOCK_CHECK(x.getDimension() == d, "an input sample of the model's dimension");
    std::vector<std::vector<double>> y(static_cast<std::size_t>(n));
    // Across MPI ranks an evaluation is its m output values, bit for bit.
    const engine::BatchCodec codec{
        [&](long i) {
          const std::vector<double>& v = y[static_cast<std::size_t>(i)];
          return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
        },
        [&](long i, const std::string& bytes) {
          std::vector<double>& v = y[static_cast<std::size_t>(i)];
          v.resize(bytes.size() / sizeof(double));
          std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
        }};
    engine::BatchOptions batch;
    batch.threads = options_->threads;
    batch.codec = &codec;
    long finished = 0;
    if (options_->progress) {
      batch.on_finished = [&](long) {
        ++finished;
        engine::Report(options_->progress,
                       engine::ProgressEvent{"evaluations",
                                             static_cast<double>(counter_->evaluations + finished),
                                             static_cast<double>(options_->planned), 0,
                                             options_->stage, ""});
      };
    }
    const std::vector<engine::EvaluationStatus> status = engine::RunBatch(
        n,
        [&](long i) {
          std::vector<double> u(d);
          for (std::size_t j = 0; j < d; ++j) {
            const double xj = x(static_cast<OT::UnsignedInteger>(i), j);
            u[j] = space_ == InputSpace::kStandardNormal ? UnitFromStandardNormal(xj) : InsideUnit(xj);
          }
          y[static_cast<std::size_t>(i)] = model_->evaluate(u);
          TUMBLEDOCK_CHECK(y[static_cast<std::size_t>(i)].size() == m,
                           "the model returns one value per output");
        },
        batch);
    engine::RethrowFirstFailure(status);
    counter_->evaluations += n;
    callsNumber_.fetchAndAdd(static_cast<OT::UnsignedInteger>(n));
    OT::Sample out(static_cast<OT::UnsignedInteger>(n), static_cast<OT::UnsignedInteger>(m));
    for (long i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < m; ++k) {
        out(static_cast<OT::UnsignedInteger>(i), k) = y[static_cast<std::size_t>(i)][k];
      }
    }
    out.setDescription(getOutputDescription());
    return out;
  }

 private:
  std::shared_ptr<const UnitModel> model_;
  InputSpace space_;
  const ModelRunOptions* options_;
  ModelCounter* counter_;
};

}  // namespace

double InsideUnit(double u) {
  constexpr double kInside = 1e-300;
  return std::clamp(u, kInside, 1.0 - std::numeric_limits<double>::epsilon() / 2);
}

double UnitFromStandardNormal(double z) {
  // Φ(z) = erfc(−z/√2)/2, accurate in both tails.
  return InsideUnit(0.5 * std::erfc(-z / std::sqrt(2.0)));
}

OT::Function ToOpenTurnsFunction(const UnitModel& model, InputSpace space,
                                 const ModelRunOptions* options, ModelCounter* counter) {
  TUMBLEDOCK_CHECK(!model.inputs.empty() && !model.outputs.empty() && model.evaluate,
                   "a model with inputs, outputs and an evaluation");
  return OT::Function(
      EngineEvaluation(std::make_shared<const UnitModel>(model), space, options, counter));
}

OT::Distribution InputDistribution(InputSpace space, int dimensions) {
  if (space == InputSpace::kStandardNormal) return OT::Normal(static_cast<OT::UnsignedInteger>(dimensions));
  OT::Collection<OT::Distribution> marginals(static_cast<OT::UnsignedInteger>(dimensions),
                                             OT::Uniform(0.0, 1.0));
  return OT::ComposedDistribution(marginals);
}

void SeedOpenTurns(std::uint64_t seed) {
  // OpenTURNS seeds its Mersenne twister with an unsigned integer; fold the 64-bit seed.
  OT::RandomGenerator::SetSeed(static_cast<OT::UnsignedInteger>(seed ^ (seed >> 32)));
}

}  // namespace tumbledock::analysis
