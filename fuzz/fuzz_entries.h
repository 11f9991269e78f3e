#pragma once
/// The entry functions of the fuzz harnesses (docs/ci.md), shared by the libFuzzer executables
/// (study_reader_fuzz.cpp, journal_reader_fuzz.cpp, built with -DTUMBLEDOCK_FUZZ=ON) and by the
/// normal build's GoogleTest that replays the committed corpus and regression inputs
/// (tests/fuzz/fuzz_inputs_test.cpp). An expected rejection of bad input is a return value; any
/// other exception escapes, and the caller (libFuzzer, or the test) reports it as a finding.
#include <cstddef>
#include <cstdint>

namespace tumbledock::fuzz {

enum class Outcome { kAccepted, kRejected };

/// Bytes as a study file: strict JSON parse (schema::ParseJsonStrict), then
/// study::LoadStudyFromJson. kRejected when either throws ConfigError (the only way bad input may
/// be refused: the CLI maps it to exit 2).
Outcome ReadStudyBytes(const std::uint8_t* data, std::size_t size);

/// Bytes as a journal: split at '\n', every line given to analysis::ParseRecord (campaign
/// cases.jsonl) and to search::EvaluationCache::Load (restart.jsonl). Both are documented to
/// refuse a torn or foreign line by their result (nullopt, false), never by throwing.
/// kAccepted when some line was a record of either kind.
Outcome ReadJournalBytes(const std::uint8_t* data, std::size_t size);

}  // namespace tumbledock::fuzz
