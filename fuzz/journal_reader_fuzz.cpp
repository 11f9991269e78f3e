// libFuzzer harness: bytes → lines → analysis::ParseRecord and search::EvaluationCache::Load
// (fuzz_entries.h), the readers of cases.jsonl and restart.jsonl on --resume. They refuse a bad
// line by their result; any exception, crash or sanitizer report is a finding (docs/ci.md).
#include <cstddef>
#include <cstdint>

#include "fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)tumbledock::fuzz::ReadJournalBytes(data, size);
  return 0;
}
