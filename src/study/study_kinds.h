#pragma once
/// The one table of study kinds: each kind's name in a study file, the sections it reads besides
/// the simulation sections every kind has, and how the application runs it. A new kind is one row
/// here, one job type below this layer and one runner + output writer above it
/// (docs/architecture.md lists the files).
#include <optional>
#include <string>
#include <vector>

namespace tumbledock::study {

/// simulation: one docking run; montecarlo: N cases drawn from parameter distributions;
/// sweep: a full grid over one to three parameters; feasibility: the mission report composing the
/// other kinds; worstcase, design, sizing: NLopt searches over an uncertain set; boundary: where
/// the wheels begin to saturate.
enum class StudyKind { kSimulation, kMonteCarlo, kSweep, kFeasibility, kWorstCase, kDesign, kSizing,
                       kBoundary, kReliability, kSensitivity };

struct StudyKindInfo {
  StudyKind kind;
  const char* name;      ///< the value of /kind
  bool campaign;         ///< reads /campaign (reliability, sensitivity: its parameters only)
  bool search;           ///< reads /search (a search kind, or an inner search)
  bool boundary;         ///< reads /boundary
  bool feasibility;      ///< reads /feasibility
  bool threaded;         ///< runs its evaluations on the engine's threads (--threads)
  bool resumable;        ///< --resume continues its journal
  const char* summary;   ///< one line for help texts and docs
};

/// Every kind, in the order of StudyKind.
const std::vector<StudyKindInfo>& StudyKinds();
const StudyKindInfo& InfoOf(StudyKind kind);
/// The kind named `name`, or nullopt.
std::optional<StudyKind> KindNamed(const std::string& name);
/// The names of every kind, in table order.
std::vector<std::string> KindNames();
const char* ToString(StudyKind kind);

}  // namespace tumbledock::study
