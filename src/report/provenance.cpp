#include "report/provenance.h"

#include <ctime>

#include "report/build_info.h"
#include "report/git_commit.h"

namespace tumbledock::report {

std::string IsoUtc(std::chrono::system_clock::time_point time) {
  const std::time_t t = std::chrono::system_clock::to_time_t(time);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

nlohmann::json ProvenanceJson(const Provenance& p) {
  const double wall = std::chrono::duration<double>(p.end - p.start).count();
  return nlohmann::json{
      {"tool", "tumbledock"},
      {"version", kToolVersion},
      {"git_commit", kGitCommit},
      {"seed", p.seed},
      {"threads", p.threads},
      {"start_time", IsoUtc(p.start)},
      {"end_time", IsoUtc(p.end)},
      {"wall_time_s", wall},
      {"study_file", p.study_file},
      {"build", kBuildDescription},
  };
}

}  // namespace tumbledock::report
