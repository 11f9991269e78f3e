#pragma once
/// Evaluations already made, as Dakota's restart file keeps them: the objective's answer at a
/// point, looked up before simulating, so a resumed search, design, sizing or boundary replays
/// what its killed run had evaluated and simulates only the rest — to the same numbers, since
/// every search is deterministic in the answers it gets.
///
/// Key: the objective's identity (search/worst_case.cpp: the uncertain set with its fixed
/// values and the settings that shape a point's outcome — the base spec is the same for every
/// search of one run) and the point's coordinates bit for bit. An answer is kept exactly (CBOR:
/// doubles bit for bit, NaN included). Thread-safe; `sink` receives each new entry's line, under
/// the cache's lock (the app appends it to the run's journal).
#include <cstdint>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace tumbledock::search {

struct CachedAnswer {
  double value = 0.0;
  bool failed = false;
  bool stop = false;
  nlohmann::json detail;
};

class EvaluationCache {
 public:
  using Sink = std::function<void(const std::string& line)>;
  explicit EvaluationCache(Sink sink = {}) : sink_(std::move(sink)) {}

  /// The key of the point x of the objective `identity`.
  static std::string Key(const std::string& identity, const std::vector<double>& x);

  /// An entry from a journal line; false (and nothing kept) when the line is not one (a torn
  /// tail): the caller decides what that means.
  bool Load(const std::string& line);
  std::optional<CachedAnswer> Find(const std::string& key);
  /// Keeps a new answer and gives its line to the sink (a key already kept is left as it is).
  void Record(const std::string& key, const CachedAnswer& answer);

  long Size() const;
  long Hits() const;  ///< answers Find returned

 private:
  mutable std::mutex mutex_;
  std::unordered_map<std::string, CachedAnswer> answers_;
  Sink sink_;
  long hits_ = 0;
};

}  // namespace tumbledock::search
