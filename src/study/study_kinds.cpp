#include "study/study_kinds.h"

#include <cassert>

namespace tumbledock::study {

const std::vector<StudyKindInfo>& StudyKinds() {
  // clang-format off
  static const std::vector<StudyKindInfo> kinds = {
      //  kind                     name           campaign search boundary feasibility threaded resumable
      {StudyKind::kSimulation,  "simulation",  false, false, false, false, false, false,
       "one docking run with its trajectory"},
      {StudyKind::kMonteCarlo,  "montecarlo",  true,  false, false, false, true,  true,
       "N cases drawn from parameter distributions"},
      {StudyKind::kSweep,       "sweep",       true,  false, false, false, true,  true,
       "a full grid over one to three parameters"},
      {StudyKind::kFeasibility, "feasibility", true,  true,  true,  true,  true,  true ,
       "the mission report composing the other kinds"},
      {StudyKind::kWorstCase,   "worstcase",   false, true,  false, false, true,  true ,
       "the largest wheel demand over an uncertain set (NLopt)"},
      {StudyKind::kDesign,      "design",      false, true,  false, false, true,  true ,
       "the controller weights that make the worst case least bad"},
      {StudyKind::kSizing,      "sizing",      false, true,  false, false, true,  true ,
       "the smallest wheel whose worst case captures without saturating"},
      {StudyKind::kBoundary,    "boundary",    false, true,  true,  false, true,  true ,
       "the critical debris spin where the wheels begin to saturate"},
      {StudyKind::kReliability, "reliability", true,  false, false, false, true,  false,
       "the probability a run quantity exceeds a threshold (subset simulation, OpenTURNS)"},
      {StudyKind::kSensitivity, "sensitivity", true,  false, false, false, true,  false,
       "which uncertain inputs drive a run quantity (Sobol' indices, OpenTURNS)"},
  };
  // clang-format on
  return kinds;
}

const StudyKindInfo& InfoOf(StudyKind kind) {
  const StudyKindInfo& info = StudyKinds()[static_cast<std::size_t>(kind)];
  assert(info.kind == kind && "StudyKinds() must follow the order of StudyKind");
  return info;
}

std::optional<StudyKind> KindNamed(const std::string& name) {
  for (const StudyKindInfo& k : StudyKinds()) {
    if (name == k.name) return k.kind;
  }
  return std::nullopt;
}

std::vector<std::string> KindNames() {
  std::vector<std::string> names;
  for (const StudyKindInfo& k : StudyKinds()) names.push_back(k.name);
  return names;
}

const char* ToString(StudyKind kind) { return InfoOf(kind).name; }

}  // namespace tumbledock::study
