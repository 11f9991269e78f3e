// How the parallel phases' runs cross MPI ranks (engine/batch.h, "Ranks"): a Run's evaluations,
// its stop request and the phase's extra slot as CBOR, which keeps every double bit for bit
// (NaN and infinities in an evaluation's detail included, which JSON text would turn into null).
#include <cstdint>

#include "search/optimiser_internal.h"

namespace tumbledock::search::internal {
namespace {

using nlohmann::json;

json EvaluationRecord(const Evaluation& e) {
  return {{"i", e.index}, {"p", static_cast<int>(e.phase)}, {"s", e.start}, {"x", e.x},
          {"v", e.value}, {"f", e.failed}, {"stop", e.stop}, {"d", e.detail}};
}

Evaluation EvaluationFromRecord(const json& j) {
  Evaluation e;
  e.index = j.at("i").get<long>();
  e.phase = static_cast<Phase>(j.at("p").get<int>());
  e.start = j.at("s").get<int>();
  e.x = j.at("x").get<std::vector<double>>();
  e.value = j.at("v").get<double>();
  e.failed = j.at("f").get<bool>();
  e.stop = j.at("stop").get<bool>();
  e.detail = j.at("d");
  return e;
}

}  // namespace

engine::BatchCodec RunCodec(std::vector<Run>& runs, ExtraSlot extra) {
  engine::BatchCodec codec;
  codec.save = [&runs, extra](long i) {
    const Run& run = runs[static_cast<std::size_t>(i)];
    json evaluations = json::array();
    for (const Evaluation& e : run.evaluations) evaluations.push_back(EvaluationRecord(e));
    json j = {{"e", std::move(evaluations)}, {"stop", run.stop_requested},
              {"why", run.stop_message}};
    if (extra.save) j["extra"] = extra.save(i);
    const std::vector<std::uint8_t> bytes = json::to_cbor(j);
    return std::string(bytes.begin(), bytes.end());
  };
  codec.load = [&runs, extra](long i, const std::string& bytes) {
    const json j = json::from_cbor(bytes);
    Run& run = runs[static_cast<std::size_t>(i)];
    run.evaluations.clear();
    for (const json& e : j.at("e")) run.evaluations.push_back(EvaluationFromRecord(e));
    run.stop_requested = j.at("stop").get<bool>();
    run.stop_message = j.at("why").get<std::string>();
    if (extra.load) extra.load(i, j.at("extra"));
    // Another rank's answers go into this rank's restart journal too: rank 0's is the run's.
    if (EvaluationCache* cache = run.options->cache) {
      for (const Evaluation& e : run.evaluations) {
        cache->Record(EvaluationCache::Key(run.options->identity, e.x), {e.value, e.failed, e.stop, e.detail});
      }
    }
    // The observer sees what another rank evaluated as it arrives, as it sees its own.
    if (*run.observer) {
      const std::lock_guard<std::mutex> lock(*run.observer_mutex);
      for (const Evaluation& e : run.evaluations) (*run.observer)(e);
    }
  };
  return codec;
}

}  // namespace tumbledock::search::internal
