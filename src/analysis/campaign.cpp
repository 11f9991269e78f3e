#include "analysis/campaign.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <sstream>

#include "analysis/diagnosis_json.h"
#include "analysis/json_values.h"
#include "engine/batch.h"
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

/// Reads the journal's complete records; truncates a torn tail so appends start on a new line.
/// The journal is opened without following a symbolic link (core/safe_file.h): resume continues
/// it in place, so a link there would have its target truncated and appended to.
std::vector<CaseRecord> RecoverJournal(const std::string& path) {
  std::vector<CaseRecord> records;
  const std::optional<std::string> journal = ReadRegularFile(path);
  if (!journal) return records;
  const std::string& text = *journal;
  std::size_t good_end = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // no newline: torn last line
    std::optional<CaseRecord> r = ParseRecord(text.substr(pos, nl - pos));
    if (!r) break;  // a torn or foreign line: drop it and everything after it
    records.push_back(std::move(*r));
    pos = nl + 1;
    good_end = pos;
  }
  if (good_end < text.size()) {
    TruncateRegularFile(path, static_cast<off_t>(good_end));
  }
  return records;
}

/// A journal written by another study (another seed, other distributions) would pass for this
/// one's if only the stored study copy were compared (a second run into the same folder replaces
/// that copy): each record's parameters must be the ones this study draws for its index.
void CheckRecordsAreThisStudys(const std::vector<CaseRecord>& records, const CaseSampler& sampler,
                               const std::string& journal_path) {
  for (const CaseRecord& r : records) {
    CaseParameters expected;
    expected.index = r.index;
    try {
      expected = sampler.Case(r.index);
    } catch (const std::exception&) {
      // A case whose drawing throws was recorded with no parameters (MakeErrorRecord).
    }
    const json stored = json::parse(r.line, nullptr, /*allow_exceptions=*/false);
    if (stored.is_object() && stored["parameters"] == ParametersJson(expected)) continue;
    throw ConfigError(journal_path, "",
                      "case " + std::to_string(r.index) + " in the journal has other parameters "
                      "than this study draws for it, so the journal was written by another study "
                      "or seed and its cases cannot be mixed; run without --resume, or into a "
                      "fresh --out folder");
  }
}

class Journal {
 public:
  explicit Journal(const std::string& path) : path_(path) {
    fd_ = OpenNoFollow(path, O_WRONLY | O_APPEND | O_CREAT);
  }
  ~Journal() {
    if (fd_ >= 0) ::close(fd_);
  }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  /// One write() per record, then fdatasync: a finished case survives any kill.
  void Append(const std::string& line) {
    WriteAll(fd_, line + "\n", path_);
    if (::fdatasync(fd_) != 0) throw std::runtime_error(FileError("cannot sync", path_, errno));
  }

 private:
  std::string path_;
  int fd_ = -1;
};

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

CampaignRun RunCampaign(const CaseSampler& sampler, const CaseFunction& run_case,
                        const CampaignOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir(options.directory);
  const std::string journal_path = (dir / kJournalFile).string();
  const std::string study_path = (dir / kStudyCopyFile).string();
  const long total = sampler.design().cases;

  CampaignRun run;
  std::vector<CaseRecord> records;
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
    for (CaseRecord& r : RecoverJournal(journal_path)) {
      if (r.index < 0 || r.index >= total) continue;
      records.push_back(std::move(r));
    }
    CheckRecordsAreThisStudys(records, sampler, journal_path);
  } else {
    WriteFileAtomically(study_path, options.study_text + "\n");
    WriteFileAtomically(journal_path, "");
  }
  std::vector<char> done(static_cast<std::size_t>(total), 0);
  std::vector<CaseRecord> unique;
  for (CaseRecord& r : records) {
    if (done[static_cast<std::size_t>(r.index)]) continue;  // a duplicate line: keep the first
    done[static_cast<std::size_t>(r.index)] = 1;
    unique.push_back(std::move(r));
  }
  records = std::move(unique);
  run.resumed = static_cast<long>(records.size());

  std::vector<long> todo;
  for (long i = 0; i < total; ++i) {
    if (!done[static_cast<std::size_t>(i)]) todo.push_back(i);
  }

  Journal journal(journal_path);
  Progress progress(options, total, run.resumed);
  std::atomic<bool> stop{false};
  std::exception_ptr journal_error;
  long ran = 0;
  const long n_todo = static_cast<long>(todo.size());
  const int threads = std::max(1, options.threads);

  // One slot per case to run; the journal, progress and the stop rule follow each finished case
  // (serialised by the engine). Every failure of a case becomes its record, so none escapes.
  std::vector<CaseRecord> finished(static_cast<std::size_t>(n_todo));
  // Across MPI ranks a finished case is its journal line (engine/batch.h, "Ranks").
  const engine::BatchCodec codec{
      [&](long k) { return finished[static_cast<std::size_t>(k)].line; },
      [&](long k, const std::string& line) {
        std::optional<CaseRecord> r = ParseRecord(line);
        if (!r) throw InternalError("a case record that does not parse after crossing ranks");
        finished[static_cast<std::size_t>(k)] = std::move(*r);
      }};
  engine::BatchOptions batch;
  batch.threads = threads;
  batch.codec = &codec;
  batch.cancel = &stop;
  batch.on_finished = [&](long k) {
    if (stop.load()) return;
    try {
      CaseRecord& record = finished[static_cast<std::size_t>(k)];
      journal.Append(record.line);
      progress.Finished(record);
      records.push_back(record);  // a copy: across MPI ranks the batch sends its slot afterwards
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
    CaseRecord& record = finished[static_cast<std::size_t>(k)];
    try {
      parameters = sampler.Case(parameters.index);
    } catch (const std::exception& e) {
      record = MakeErrorRecord(parameters, e.what());
      return;
    } catch (...) {
      record = MakeErrorRecord(parameters, "unknown exception");
      return;
    }
    record = EvaluateCase(parameters, run_case);
  }, batch);
  if (journal_error) std::rethrow_exception(journal_error);

  std::sort(records.begin(), records.end(),
            [](const CaseRecord& a, const CaseRecord& b) { return a.index < b.index; });
  run.ran = ran;
  run.complete = static_cast<long>(records.size()) == total;
  if (run.complete) {
    // Index order on disk: the same bytes for any thread count or interruption history.
    std::string text;
    for (const CaseRecord& r : records) text += r.line + "\n";
    WriteFileAtomically(journal_path, text);
  }
  run.records = std::move(records);
  run.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace tumbledock::analysis
