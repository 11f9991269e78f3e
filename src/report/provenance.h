#pragma once
/// Where a result came from: enough to rerun it (tool version, commit, seed, threads, times).
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace tumbledock::report {

struct Provenance {
  std::string study_file;
  std::uint64_t seed = 0;
  int threads = 1;
  std::chrono::system_clock::time_point start;
  std::chrono::system_clock::time_point end;
};

/// The provenance object of report.json (schemas/report.schema.json).
nlohmann::json ProvenanceJson(const Provenance& provenance);

/// UTC ISO-8601 time with seconds, e.g. 2026-12-13T02:10:46Z.
std::string IsoUtc(std::chrono::system_clock::time_point time);

}  // namespace tumbledock::report
