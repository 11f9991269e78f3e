#!/usr/bin/env bash
# The ASan + UBSan job (issue 17; docs/ci.md): the shared instrumented clang build of
# scripts/sanitized-build.sh (build-sanitize/), of the tumbledock binary and the quick test
# executables; runs those tests, `tumbledock validate` of every committed study (exit 0) and every
# malformed one (exit 2), and `tumbledock run` of small studies. Any sanitizer report fails the
# job (exit 1). Runs alone or from scripts/test.sh.
#   SANITIZE_BUILD_DIR=DIR    another build folder (default build-sanitize/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$root/build-sanitize}

# Test executables that exercise the library quickly (measured, docs/ci.md; fuzz replays the fuzz
# harnesses' committed inputs through the library too). Left out: sim (long closed-loop runs),
# cli, app, feasibility, boundary, report, reports (end-to-end runs of whole studies, minutes each
# even without sanitizers), architecture (reads sources only).
test_folders=(core math riccati dynamics control study schemas analysis search fuzz)
# search: only its tests without closed-loop runs (the optimiser on analytic objectives, the
# restart journal's reader, the evaluation ceiling). Its searches of simulations (15 s in the
# Release build) took more than 10 min here; `run worstcase_tiny.json` below runs that code.
declare -A test_filters=(
  [search]='Optimiser.*:EvaluationCache.*:EvaluationCeiling.*:RunawayObjective.*'
)
targets=(tumbledock)
for f in "${test_folders[@]}"; do targets+=("${f}_tests"); done
"$root/scripts/sanitized-build.sh" "${targets[@]}"

# clang's runtime finds llvm-symbolizer by that name only; Debian's llvm-14 installs it here.
[[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]] && export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
# halt_on_error/abort_on_error off, exitcode 1: a report ends the process with a failure that the
# checks below see. Leak suppressions: scripts/lsan.supp (each says which library and why).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/scripts/ubsan.supp"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}

failures=()
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
# run NAME EXPECTED_EXIT COMMAND...: fails NAME when the exit differs or a sanitizer spoke.
run() {
  local name=$1 expected=$2; shift 2
  local status=0
  "$@" >"$log/out" 2>&1 || status=$?
  if grep -qE "^(==[0-9]+==ERROR|SUMMARY: (Address|Undefined|Leak)Sanitizer)|runtime error:" "$log/out"; then
    echo "sanitize: FAIL $name: sanitizer report" >&2; grep -A40 -m1 -E "ERROR|runtime error" "$log/out" >&2
    failures+=("$name")
  elif ((status != expected)); then
    echo "sanitize: FAIL $name: exit $status, expected $expected" >&2; tail -30 "$log/out" >&2
    failures+=("$name")
  fi
}

start=$SECONDS
for f in "${test_folders[@]}"; do
  t0=$SECONDS
  run "${f}_tests" 0 "$build/tests/$f/${f}_tests" --gtest_brief=1 --gtest_filter="${test_filters[$f]:-*}"
  echo "sanitize: ${f}_tests $((SECONDS - t0)) s" >&2
done
tool=$build/tumbledock
for s in "$root"/studies/*.json; do run "validate $(basename "$s")" 0 "$tool" validate "$s"; done
# Every malformed study of the gallery is refused by fuzz_tests above, in one process (one
# start-up instead of 320: 0.75 s each here); the CLI's exit code 2 for them is a test of the
# main suite.
out=$(mktemp -d)
trap 'rm -rf "$log" "$out"' EXIT
# A campaign and a search end to end (the engine, the journals, the reports). No boundary or
# feasibility study: the smallest took > 4 min under GCC's ASan, and every closed-loop step runs
# ≈ 60 times slower than in the Release build here (docs/ci.md).
for s in tests/sanitize/montecarlo_tiny.json tests/sanitize/worstcase_tiny.json; do
  t0=$SECONDS
  run "run $(basename "$s")" 0 "$tool" run "$root/$s" --quiet --threads 2 --out "$out/$(basename "$s" .json)"
  echo "sanitize: run $(basename "$s") $((SECONDS - t0)) s" >&2
done
echo "sanitize: tests and runs $((SECONDS - start)) s" >&2

if ((${#failures[@]})); then
  echo "sanitize: ${#failures[@]} failed: ${failures[*]}" >&2
  exit 1
fi
echo "sanitize: all passed" >&2
