#include "feasibility/verdict_sentence.h"

#include <algorithm>
#include <cctype>

#include "core/format.h"

namespace tumbledock::feasibility {

std::string VerdictSentence(Verdict verdict, bool low_confidence, const SuccessProbability& p,
                            const std::vector<Driver>& drivers, const Remedies& remedies) {
  std::string verdict_word = ToString(verdict);
  verdict_word[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(verdict_word[0])));
  std::string s = verdict_word +
                  (low_confidence ? " (low confidence): " : " (normal confidence): ") +
                  SuccessProbabilityText(p) + "; ";
  if (drivers.empty()) {
    s += "drivers: not analysed (no sensitivity part)";
  } else {
    std::vector<Driver> ranked = drivers;
    std::stable_sort(ranked.begin(), ranked.end(), [](const Driver& a, const Driver& b) {
      return a.total_index > b.total_index;
    });
    s += ranked.size() == 1 ? "main driver: " : "main drivers: ";
    for (std::size_t i = 0; i < ranked.size() && i < kMainDrivers; ++i) {
      s += (i == 0 ? "" : ", ") + ranked[i].name +
           FormatNumbers(" (S_T %.2f)", ranked[i].total_index);
    }
  }
  return s + "; cheapest remedy: " + remedies.cheapest_text + ".";
}

}  // namespace tumbledock::feasibility
