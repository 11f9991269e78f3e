// libFuzzer harness: bytes → strict JSON parse → study::LoadStudyFromJson (fuzz_entries.h).
// A ConfigError is the expected refusal; a crash, another exception escaping, a sanitizer report,
// a hang or a memory blow-up is a finding (scripts/fuzz.sh, docs/ci.md).
#include <cstddef>
#include <cstdint>

#include "fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)tumbledock::fuzz::ReadStudyBytes(data, size);
  return 0;
}
