#pragma once
/// A campaign: runs the cases of a CampaignDesign as one batch on the evaluation engine
/// (engine/batch.h, its threads), streams each finished case to a journal (DIR/cases.jsonl,
/// analysis/case_journal.h), resumes an interrupted campaign; the statistics and the report read
/// the records back from the journal, streamed.
///
/// Layering: a campaign knows nothing of study files. The caller supplies a CaseFunction (the
/// app: scenario::RunCaseAt, the case's parameters applied to a copy of the base simulation);
/// this file owns the journal, resume, progress and the statistics.
///
/// Determinism: a case's parameters depend on (seed, index) only (analysis/sampling.h) and a
/// record holds nothing that depends on threads or timing, so the records are byte-identical for
/// any thread count and completion order. When the campaign completes, cases.jsonl is rewritten
/// in index order (atomically), so the file itself is identical too.
///
/// Crash safety: each record is one line, appended with a single write() under a lock and
/// fdatasync()'d within 100 ms (analysis/case_journal.h). A kill (even -9) leaves every finished
/// case on disk and at most one torn last line; resume drops a line that does not parse (and anything after it) and runs
/// the missing cases only. The resolved study is stored as DIR/campaign_study.json; resuming
/// with a different study is refused (ConfigError, exit 2). Without resume, the folder's journal
/// is started afresh.
///
/// Memory is flat in the number of cases (issue 19): a record (≈ 1.5 kB of JSON) lives from its
/// case's end until its line is appended to the journal, then is freed; what is kept per case is
/// the journal's offset and length of its line (12 bytes). Across MPI ranks (engine/batch.h) the
/// engine gathers every slot on every rank, so there the records live until the batch ends.
///
/// Failure policy: every exception a case throws is caught inside the parallel region and becomes
/// a record with status "error" and the exception's message; numerical outcomes (no stabilising
/// Riccati solution, divergence, timeout) are statuses of sim::RunMetrics.
///
/// Peak wheel momentum is recorded as the run reached it under the case's own limits: a case
/// whose wheels saturate records saturated = true and a peak at the envelope (H_max), not the
/// momentum it would have demanded without a limit.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/sampling.h"
#include "engine/progress.h"
#include "scenario/case_parameters.h"

namespace tumbledock::analysis {

/// What a case function returns: the run's metrics and the wheel envelope it ran with.
using scenario::CaseOutcome;
/// Runs one case. Called concurrently from several threads: it must not share mutable state.
using CaseFunction = std::function<CaseOutcome(const CaseParameters&)>;

/// One finished case, as stored (one JSON object per line) and as used by the statistics.
struct CaseRecord {
  long index = 0;
  std::string status;   ///< ok, not_captured, riccati_failure, diverged, error
  std::string message;
  bool captured = false;
  bool saturated = false;
  bool has_metrics = false;                 ///< false for status "error"
  /// metrics.diagnosis.reason (sim::NonCaptureReason name; "none" when captured); "" for an
  /// error record or a journal line written before the diagnosis existed.
  std::string diagnosis_reason;
  double peak_wheel_momentum = 0.0;         ///< [N·m·s]
  std::optional<double> wheel_momentum_limit;  ///< [N·m·s]
  std::vector<NamedValue> parameters;
  std::string line;  ///< the JSON line as written (no newline)
  /// Feasible: captured without saturating the wheels.
  bool Feasible() const { return captured && !saturated; }
};

/// The record of a case: index, parameters, status, message and MODEL.md's metrics, with the
/// run's compact diagnosis under metrics.diagnosis (analysis/diagnosis_json.h).
CaseRecord MakeRecord(const CaseParameters& parameters, const CaseOutcome& outcome);
/// The record of a case whose function threw.
CaseRecord MakeErrorRecord(const CaseParameters& parameters, const std::string& message);
/// The record of one case: `run_case`'s outcome, or an error record with what it threw (never
/// throws: a failing case is data). What every campaign case and EvaluateCases run.
CaseRecord EvaluateCase(const CaseParameters& parameters, const CaseFunction& run_case);
/// The records of given cases (any parameter values: a user's optimiser or surrogate, the
/// Python module's evaluate) as one batch on the engine: records[i] is cases[i]'s, identical for
/// any thread count. No journal is written.
std::vector<CaseRecord> EvaluateCases(const std::vector<CaseParameters>& cases,
                                      const CaseFunction& run_case, int threads);
/// Parses a journal line; nullopt when it is torn or not a record.
std::optional<CaseRecord> ParseRecord(const std::string& line);

/// Receives records one at a time.
using RecordVisitor = std::function<void(const CaseRecord&)>;
/// Passes every record of a campaign, in case-index order, to the visitor; may be called more
/// than once (the statistics read the records twice). A campaign's records come from its journal
/// (CampaignRun::Records, streamed); records in memory (tests, EvaluateCases) from RecordsOf.
using RecordSource = std::function<void(const RecordVisitor&)>;
/// The records of `records` (sorted by index), which must outlive the source.
RecordSource RecordsOf(const std::vector<CaseRecord>& records);

struct CampaignOptions {
  std::string directory;       ///< output folder (created by the caller)
  int threads = 1;             ///< engine threads (≥ 1)
  bool resume = false;         ///< keep the journal's finished cases, run the missing ones
  std::string study_text;      ///< the resolved study (stored; compared on resume)
  engine::ProgressObserver progress;  ///< one event per finished case (empty: quiet)
  long stop_after = -1;        ///< testing aid: stop once this many new cases finished (−1: all)
};

struct CampaignRun {
  std::string journal;     ///< DIR/cases.jsonl: every finished case (index order when complete)
  long finished = 0;       ///< cases with a record (resumed + ran)
  long resumed = 0;        ///< cases found in the journal
  long ran = 0;            ///< cases run now
  bool complete = false;   ///< every case of the design has a record
  double wall_time = 0.0;  ///< of this invocation [s]
  /// The records, read back from the journal streamed (one in memory at a time); in index order
  /// once the campaign is complete. A line that is not a record throws std::runtime_error.
  RecordSource Records() const;
};

inline constexpr const char kJournalFile[] = "cases.jsonl";
inline constexpr const char kStudyCopyFile[] = "campaign_study.json";

/// Runs (or resumes) the campaign. Throws ConfigError when resuming a changed study.
CampaignRun RunCampaign(const CaseSampler& sampler, const CaseFunction& run_case,
                        const CampaignOptions& options);

}  // namespace tumbledock::analysis
