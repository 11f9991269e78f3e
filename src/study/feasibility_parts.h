#pragma once
/// The parts of a feasibility study (nominal, montecarlo, worstcase, boundary, sizing): which
/// kind each runs and the study it runs (PartStudyJson), bound like any study
/// (LoadStudyFromJson). app/run_feasibility.cpp runs them in this order.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/study.h"

namespace tumbledock::study {

struct FeasibilityPart {
  std::string name;
  std::string kind;
  std::string description;
  bool enabled = true;
  bool lift_limits = true;             ///< the part measures demands (all actuator limits lifted)
  std::vector<std::string> sections;   ///< composed sections it keeps
};

/// The parts in the order they run (the campaign before the searches it warm-starts).
std::vector<FeasibilityPart> FeasibilityParts(const Study& study);

/// The section a part cannot run without ("" when it has all it needs).
std::string MissingSection(const Study& study, const FeasibilityPart& part);

/// The study a part runs: the feasibility study's resolved sections with kind `kind`, the
/// sections that kind does not read removed and, with `lift_limits`, the actuator limits
/// lifted (so the part measures demands).
nlohmann::json PartStudyJson(const Study& study, const std::string& part,
                             const std::string& kind, bool lift_limits);

}  // namespace tumbledock::study
