#!/usr/bin/env bash
# The fuzz job (issue 17; docs/ci.md): builds the libFuzzer harnesses of fuzz/ in the shared
# instrumented clang build (scripts/sanitized-build.sh, build-sanitize/: ASan + UBSan +
# coverage; after scripts/sanitize.sh nothing is left to compile), replays the committed corpus and
# regression inputs, then fuzzes each harness for a fixed time (both at once, one core each).
# A crash, hang (> 10 s), memory blow-up (> 2 GB) or sanitizer report fails the job; its input is
# copied to fuzz/regressions/<kind>/ so that it can be committed as a regression test (ctest
# replays that folder: fuzz/CMakeLists.txt, tests/fuzz). Runs alone or from scripts/test.sh.
#   FUZZ_SECONDS=60       fuzzing time per harness
#   SANITIZE_BUILD_DIR=DIR  another build folder (default build-sanitize/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$root/build-sanitize}
seconds=${FUZZ_SECONDS:-60}
kinds=(study journal)

"$root/scripts/sanitized-build.sh" study_reader_fuzz journal_reader_fuzz

# clang's runtime finds llvm-symbolizer by that name only; Debian's llvm-14 installs it here.
[[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]] && export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:suppressions=$root/scripts/ubsan.supp"
options=(-rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -dict="$root/fuzz/json.dict")

# The committed inputs once (what the ctest of the fuzz build does).
start=$SECONDS
(cd "$build" && ctest --output-on-failure --no-tests=error -R '_reader_fuzz_inputs_test$')
echo "fuzz: replay of corpus and regressions $((SECONDS - start)) s" >&2

# Fuzz. New inputs go to a scratch corpus in the build folder (the committed seeds stay as they
# are); the committed corpus is read as a second, read-only corpus folder.
start=$SECONDS
pids=()
for kind in "${kinds[@]}"; do
  mkdir -p "$build/corpus/$kind" "$build/artifacts/$kind"
  rm -f "$build/artifacts/$kind"/*
  "$build/fuzz/${kind}_reader_fuzz" "${options[@]}" -max_total_time="$seconds" \
    -artifact_prefix="$build/artifacts/$kind/" \
    "$build/corpus/$kind" "$root/fuzz/corpus/$kind" >"$build/fuzz-$kind.log" 2>&1 &
  pids+=($!)
done
failed=0
for i in "${!kinds[@]}"; do
  kind=${kinds[$i]}
  status=0
  wait "${pids[$i]}" || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz-$kind.log" | grep -o '[0-9]*$' || true)
  echo "fuzz: ${kind}_reader_fuzz: ${runs:-?} executions in ${seconds} s, exit $status" >&2
  shopt -s nullglob
  artifacts=("$build/artifacts/$kind"/*)
  shopt -u nullglob
  if ((status != 0 || ${#artifacts[@]})); then
    failed=1
    grep -A30 -m1 -E "ERROR|runtime error|deadly signal|uncaught|timeout|out-of-memory" \
      "$build/fuzz-$kind.log" >&2 || tail -40 "$build/fuzz-$kind.log" >&2
    mkdir -p "$root/fuzz/regressions/$kind"
    for a in "${artifacts[@]}"; do
      cp "$a" "$root/fuzz/regressions/$kind/"
      echo "fuzz: input saved as fuzz/regressions/$kind/$(basename "$a");" \
           "reproduce: $build/fuzz/${kind}_reader_fuzz $root/fuzz/regressions/$kind/$(basename "$a")" >&2
    done
  fi
done
echo "fuzz: fuzzing $((SECONDS - start)) s" >&2
if ((failed)); then
  echo "fuzz: FAILED (log: $build/fuzz-*.log)" >&2
  exit 1
fi
echo "fuzz: no crash" >&2
