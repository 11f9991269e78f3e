#include "fuzz_entries.h"

#include <string>
#include <string_view>

#include "analysis/campaign.h"
#include "core/error.h"
#include "schema/json_io.h"
#include "search/evaluation_cache.h"
#include "study/study.h"

namespace tumbledock::fuzz {

Outcome ReadStudyBytes(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json document = schema::ParseJsonStrict(text, "fuzz.json");
    const study::Study study = study::LoadStudyFromJson(document, "fuzz.json");
    // What `validate --print` shows: the resolved study must serialise.
    (void)study.resolved.dump();
    return Outcome::kAccepted;
  } catch (const ConfigError&) {
    return Outcome::kRejected;
  }
}

Outcome ReadJournalBytes(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  search::EvaluationCache cache;
  bool any = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string line(text.substr(pos, nl - pos));
    any = analysis::ParseRecord(line).has_value() || any;
    any = cache.Load(line) || any;
    pos = nl + 1;
  }
  return any ? Outcome::kAccepted : Outcome::kRejected;
}

}  // namespace tumbledock::fuzz
