#include "analysis/campaign.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <sstream>

#include "analysis/case_journal.h"
#include "analysis/diagnosis_json.h"
#include "analysis/json_values.h"
#include "engine/batch.h"
#include "engine/ranks.h"
#include "core/atomic_file.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/safe_file.h"

namespace tumbledock::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;


json ValueJson(const std::vector<double>& v) {
  if (v.size() == 1) return NumberOrNull(v[0]);
  json a = json::array();
  for (double x : v) a.push_back(NumberOrNull(x));
  return a;
}

json MetricsJson(const CaseOutcome& o) {
  const sim::RunMetrics& m = o.metrics;
  return json{
      {"captured", m.captured},
      {"capture_time_s", m.captured ? NumberOrNull(m.capture_time) : json(nullptr)},
      {"end_time_s", NumberOrNull(m.end_time)},
      {"peak_wheel_momentum", NumberOrNull(m.peak_wheel_momentum)},
      {"peak_wheel_momentum_per_wheel", NumberOrNull(m.peak_wheel_momentum_per_wheel)},
      {"saturated", m.saturated},
      {"saturation_time_s", m.saturated ? NumberOrNull(m.saturation_time) : json(nullptr)},
      {"wheel_momentum_limit",
       ValueOrNull(o.wheel_momentum_limit)},
      {"delta_v", NumberOrNull(m.delta_v)},
      {"peak_wheel_torque", NumberOrNull(m.peak_wheel_torque)},
      {"peak_thrust", NumberOrNull(m.peak_thrust)},
      {"final_distance_m", NumberOrNull(m.final_distance)},
      {"final_speed_m_s", NumberOrNull(m.final_speed)},
      {"final_attitude_deg", NumberOrNull(m.final_attitude_error * kRadToDeg)},
      {"final_rate_deg_s", NumberOrNull(m.final_rate_error * kRadToDeg)},
      {"riccati_failures", m.riccati_failures},
      {"riccati_fallbacks", m.riccati_fallbacks},
      {"max_riccati_residual", NumberOrNull(m.max_riccati_residual)},
      {"control_steps", m.control_steps},
      {"diagnosis", CompactDiagnosisJson(m.diagnosis)},
  };
}

json ParametersJson(const CaseParameters& p) {
  json o = json::object();
  for (const NamedValue& v : p.values) o[v.name] = ValueJson(v.value);
  return o;
}

/// Counts the cases for the progress observer (engine/progress.h).
class Progress {
 public:
  Progress(const CampaignOptions& options, long total, long already)
      : observer_(options.progress), total_(total), done_(already) {}
  void Finished(const CaseRecord& r) {
    ++done_;
    if (r.status != "ok") ++not_ok_;
    engine::Report(observer_, engine::ProgressEvent{"cases", static_cast<double>(done_),
                                                    static_cast<double>(total_), not_ok_, "", ""});
  }

 private:
  engine::ProgressObserver observer_;
  long total_;
  long done_;
  long not_ok_ = 0;
};

/// A journal written by another study (another seed, other distributions) would pass for this
/// one's if only the stored study copy were compared (a second run into the same folder replaces
/// that copy): each record's parameters must be the ones this study draws for its index.
void CheckRecordIsThisStudys(const CaseRecord& r, const CaseSampler& sampler,
                             const std::string& journal_path) {
  CaseParameters expected;
  expected.index = r.index;
  try {
    expected = sampler.Case(r.index);
  } catch (const std::exception&) {
    // A case whose drawing throws was recorded with no parameters (MakeErrorRecord).
  }
  const json stored = json::parse(r.line, nullptr, /*allow_exceptions=*/false);
  if (stored.is_object() && stored["parameters"] == ParametersJson(expected)) return;
  throw ConfigError(journal_path, "",
                    "case " + std::to_string(r.index) + " in the journal has other parameters "
                    "than this study draws for it, so the journal was written by another study "
                    "or seed and its cases cannot be mixed; run without --resume, or into a "
                    "fresh --out folder");
}

}  // namespace

CaseRecord MakeRecord(const CaseParameters& p, const CaseOutcome& o) {
  CaseRecord r;
  r.index = p.index;
  r.status = sim::ToString(o.metrics.status);
  r.message = o.metrics.message;
  r.captured = o.metrics.captured;
  r.saturated = o.metrics.saturated;
  r.has_metrics = std::isfinite(o.metrics.peak_wheel_momentum);
  r.peak_wheel_momentum = o.metrics.peak_wheel_momentum;
  r.wheel_momentum_limit = o.wheel_momentum_limit;
  r.diagnosis_reason = sim::ToString(o.metrics.diagnosis.reason);
  r.parameters = p.values;
  const json j{{"index", p.index}, {"status", r.status},     {"message", r.message},
               {"parameters", ParametersJson(p)}, {"metrics", MetricsJson(o)}};
  r.line = j.dump();
  return r;
}

CaseRecord EvaluateCase(const CaseParameters& parameters, const CaseFunction& run_case) {
  try {
    return MakeRecord(parameters, run_case(parameters));
  } catch (const std::exception& e) {
    return MakeErrorRecord(parameters, e.what());
  } catch (...) {
    return MakeErrorRecord(parameters, "unknown exception");
  }
}

std::vector<CaseRecord> EvaluateCases(const std::vector<CaseParameters>& cases,
                                      const CaseFunction& run_case, int threads) {
  std::vector<CaseRecord> records(cases.size());
  engine::BatchOptions batch;
  batch.threads = threads;
  engine::RunBatch(static_cast<long>(cases.size()), [&](long i) {
    const std::size_t k = static_cast<std::size_t>(i);
    records[k] = EvaluateCase(cases[k], run_case);
  }, batch);
  return records;
}

CaseRecord MakeErrorRecord(const CaseParameters& p, const std::string& message) {
  CaseRecord r;
  r.index = p.index;
  r.status = "error";
  r.message = message;
  r.parameters = p.values;
  const json j{{"index", p.index}, {"status", r.status}, {"message", r.message},
               {"parameters", ParametersJson(p)}, {"metrics", nullptr}};
  r.line = j.dump();
  return r;
}

namespace {

std::optional<CaseRecord> ParseRecordOrThrow(const std::string& line) {
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("index") || !j["index"].is_number_integer() ||
      !j.contains("status") || !j["status"].is_string() || !j.contains("parameters") ||
      !j["parameters"].is_object() || !j.contains("metrics")) {
    return std::nullopt;
  }
  CaseRecord r;
  r.index = j["index"].get<long>();
  r.status = j["status"].get<std::string>();
  r.message = j.value("message", "");
  for (const auto& [name, value] : j["parameters"].items()) {
    NamedValue v{name, {}};
    if (value.is_array()) {
      for (const json& x : value) v.value.push_back(x.is_number() ? x.get<double>() : NAN);
    } else {
      v.value.push_back(value.is_number() ? value.get<double>() : NAN);
    }
    r.parameters.push_back(std::move(v));
  }
  const json& m = j["metrics"];
  if (m.is_object()) {
    r.captured = m.value("captured", false);
    r.saturated = m.value("saturated", false);
    r.diagnosis_reason = DiagnosisReasonOf(m);
    if (m.contains("peak_wheel_momentum") && m["peak_wheel_momentum"].is_number()) {
      r.has_metrics = true;
      r.peak_wheel_momentum = m["peak_wheel_momentum"].get<double>();
    }
    if (m.contains("wheel_momentum_limit") && m["wheel_momentum_limit"].is_number()) {
      r.wheel_momentum_limit = m["wheel_momentum_limit"].get<double>();
    }
  }
  r.line = line;
  return r;
}

}  // namespace

std::optional<CaseRecord> ParseRecord(const std::string& line) {
  // A line of the right shape can still hold a field of the wrong type ("captured": 1,
  // "message": 5): get<>/value() throw json::type_error on it, which is "not a record" too, as
  // documented (issue 17; fuzz/regressions/journal/campaign-wrong-types.jsonl).
  try {
    return ParseRecordOrThrow(line);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

RecordSource RecordsOf(const std::vector<CaseRecord>& records) {
  return [&records](const RecordVisitor& visit) {
    for (const CaseRecord& r : records) visit(r);
  };
}

RecordSource CampaignRun::Records() const {
  return [path = journal](const RecordVisitor& visit) { ForEachJournalRecord(path, visit); };
}

CampaignRun RunCampaign(const CaseSampler& sampler, const CaseFunction& run_case,
                        const CampaignOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir(options.directory);
  const std::string journal_path = (dir / kJournalFile).string();
  const std::string study_path = (dir / kStudyCopyFile).string();
  const long total = sampler.design().cases;

  CampaignRun run;
  run.journal = journal_path;
  if (options.resume) {
    const std::optional<std::string> stored_text = ReadRegularFile(study_path);
    if (!stored_text) {
      throw ConfigError(options.directory, "",
                        "nothing to resume: " + study_path + " does not exist (run without "
                        "--resume to start the campaign in this folder)");
    }
    const json stored = json::parse(*stored_text, nullptr, false);
    const json current = json::parse(options.study_text, nullptr, false);
    if (stored.is_discarded() || stored != current) {
      throw ConfigError(study_path, "",
                        "the study has changed since this campaign was started (its resolved "
                        "form differs from the copy stored here), so its cases cannot be mixed; "
                        "run without --resume, or into a fresh --out folder");
    }
  } else {
    WriteFileAtomically(study_path, options.study_text + "\n");
  }
  CaseJournal journal(journal_path, total, options.resume, [&](const CaseRecord& r) {
    CheckRecordIsThisStudys(r, sampler, journal_path);
  });
  run.resumed = journal.Count();

  std::vector<long> todo;
  for (long i = 0; i < total; ++i) {
    if (!journal.Has(i)) todo.push_back(i);
  }

  Progress progress(options, total, run.resumed);
  std::atomic<bool> stop{false};
  std::exception_ptr journal_error;
  long ran = 0;
  const long n_todo = static_cast<long>(todo.size());
  const int threads = std::max(1, options.threads);

  // One slot per case to run (8 bytes until the case finishes); the journal, progress and the
  // stop rule follow each finished case (serialised by the engine), which then frees its record.
  // Every failure of a case becomes its record, so none escapes.
  std::vector<std::unique_ptr<CaseRecord>> finished(static_cast<std::size_t>(n_todo));
  // Across MPI ranks a finished case is its journal line (engine/batch.h, "Ranks"), and the batch
  // sends every slot after the last on_finished: there the records are kept until it returns.
  const bool keep_records = engine::WorldRanks().Distributed();
  const engine::BatchCodec codec{
      [&](long k) { return finished[static_cast<std::size_t>(k)]->line; },
      [&](long k, const std::string& line) {
        std::optional<CaseRecord> r = ParseRecord(line);
        if (!r) throw InternalError("a case record that does not parse after crossing ranks");
        finished[static_cast<std::size_t>(k)] = std::make_unique<CaseRecord>(std::move(*r));
      }};
  engine::BatchOptions batch;
  batch.threads = threads;
  batch.codec = &codec;
  batch.cancel = &stop;
  batch.on_finished = [&](long k) {
    if (stop.load()) return;
    try {
      std::unique_ptr<CaseRecord>& record = finished[static_cast<std::size_t>(k)];
      journal.Append(record->index, record->line);
      progress.Finished(*record);
      if (!keep_records) record.reset();
      ++ran;
      if (options.stop_after >= 0 && ran >= options.stop_after) stop.store(true);
    } catch (...) {
      journal_error = std::current_exception();
      stop.store(true);
    }
  };
  engine::RunBatch(n_todo, [&](long k) {
    CaseParameters parameters;
    parameters.index = todo[static_cast<std::size_t>(k)];
    std::unique_ptr<CaseRecord>& record = finished[static_cast<std::size_t>(k)];
    try {
      parameters = sampler.Case(parameters.index);
    } catch (const std::exception& e) {
      record = std::make_unique<CaseRecord>(MakeErrorRecord(parameters, e.what()));
      return;
    } catch (...) {
      record = std::make_unique<CaseRecord>(MakeErrorRecord(parameters, "unknown exception"));
      return;
    }
    record = std::make_unique<CaseRecord>(EvaluateCase(parameters, run_case));
  }, batch);
  if (journal_error) std::rethrow_exception(journal_error);
  finished.clear();
  journal.Sync();  // every finished case on disk before the campaign reports (or stops)

  run.ran = ran;
  run.finished = journal.Count();
  run.complete = run.finished == total;
  // Index order on disk: the same bytes for any thread count or interruption history.
  if (run.complete) journal.RewriteInIndexOrder();
  run.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace tumbledock::analysis
