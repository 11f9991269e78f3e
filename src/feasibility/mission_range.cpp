#include "feasibility/mission_range.h"

#include <algorithm>

#include "core/constants.h"

namespace tumbledock::feasibility {
namespace {

std::optional<double> BaseValue(const std::string& name, const scenario::SimulationSpec& base) {
  if (name == "debris_spin_deg_s") return base.initial.w_DI_D.norm() / kDegToRad;
  if (name == "misalignment_mm") return base.plant.chaser.thrust_offset_C.norm() * 1e3;
  return std::nullopt;
}

}  // namespace

MissionMaximum LargestValue(const std::string& name, const search::UncertainSet* set,
                            const analysis::CampaignDesign& campaign,
                            const scenario::SimulationSpec& base) {
  MissionMaximum m;
  auto observe = [&](double v, const char* from) {
    m.value = m.value ? std::max(*m.value, v) : v;
    if (m.from.find(from) == std::string::npos)
      m.from += (m.from.empty() ? "" : ", ") + std::string(from);
  };
  if (set != nullptr) {
    if (const search::SearchParameter* p = set->Find(name)) {
      if (!p->fixed.empty())
        observe(p->fixed.front(), "search set");
      else if (!p->upper.empty())
        observe(p->upper.front(), "search set");
    }
  }
  bool unbounded = false;
  for (const analysis::ParameterDistribution& d : campaign.parameters) {
    if (d.name != name) continue;
    switch (d.kind) {
      case analysis::DistributionKind::kUniform:
        observe(d.max, "campaign");
        break;
      case analysis::DistributionKind::kFixed:
        if (!d.value.empty()) observe(d.value.front(), "campaign");
        break;
      default:
        unbounded = true;
        break;
    }
  }
  if (!m.value && !unbounded) {
    m.value = BaseValue(name, base);
    m.from = m.value ? "base simulation" : "not a parameter of the study";
  }
  if (unbounded) {
    m.from += std::string(m.from.empty() ? "" : "; ") +
              "the campaign's normal distribution has no largest value (left out)";
  }
  return m;
}

}  // namespace tumbledock::feasibility
