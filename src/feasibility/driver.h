#pragma once
/// A driver of a feasibility study's outcome: an uncertain parameter ranked by a variance-based
/// sensitivity analysis (Sobol' indices of the success or demand over the campaign's
/// distributions). Filled by a sensitivity part; empty when there is none.
#include <optional>
#include <string>

namespace tumbledock::feasibility {

struct Driver {
  std::string name;                   ///< the case parameter (its unit in the name)
  double total_index = 0.0;           ///< S_T [-]
  std::optional<double> first_index;  ///< S_1 [-], when estimated
};

}  // namespace tumbledock::feasibility
