#!/usr/bin/env bash
# The ASan + UBSan job (issue 17; docs/ci.md): a GCC build in build-asan/ with
# -fsanitize=address,undefined -fno-sanitize-recover=all at -O1 -g, of the tumbledock binary and
# the quick test executables only; runs those tests, `tumbledock validate` of every committed
# study (exit 0) and every malformed one (exit 2), and `tumbledock run` of small studies.
# Any sanitizer report fails the job (exit 1). Runs alone or from scripts/test.sh.
#   scripts/sanitize.sh [CMAKE_ARGS...]   build + everything (extra arguments go to cmake)
#   SANITIZE_BUILD_DIR=DIR                another build folder (default build-asan/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$root/build-asan}

# Test executables that exercise the library quickly (measured, docs/ci.md; fuzz replays the fuzz
# harnesses' committed inputs through the GCC build too). Left out: sim
# (long closed-loop runs), cli, app, feasibility, boundary, report, reports (end-to-end runs of
# whole studies, minutes each even without sanitizers), architecture (reads sources only).
test_folders=(core math riccati dynamics control study schemas analysis search fuzz)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
                                         -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# RelWithDebInfo with -O1 instead of -O2: ASan's recommended level (readable stacks, fast enough).
# -g1: line tables for file:line in reports, without full debug info (compile time, docs/ci.md).
# NDEBUG as in the Release build: what is checked is the code that ships.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DTUMBLEDOCK_SANITIZE=ON -DTUMBLEDOCK_BUILD_BENCH=OFF "${launcher[@]}" "$@" >/dev/null
targets=(tumbledock)
for f in "${test_folders[@]}"; do targets+=("${f}_tests"); done
start=$SECONDS
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
echo "sanitize: build $((SECONDS - start)) s" >&2

# halt_on_error/abort_on_error off, exitcode 1: a report ends the process with a failure that the
# checks below see. Leak suppressions: scripts/lsan.supp (each says which library and why).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/scripts/ubsan.supp"
# Open MPI as root (the CI machine) refuses to start without these.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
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
  run "${f}_tests" 0 "$build/tests/$f/${f}_tests" --gtest_brief=1
  echo "sanitize: ${f}_tests $((SECONDS - t0)) s" >&2
done
tool=$build/tumbledock
for s in "$root"/studies/*.json; do run "validate $(basename "$s")" 0 "$tool" validate "$s"; done
for s in "$root"/tests/cli/bad_studies/*.json; do
  [[ $(basename "$s") == manifest.json ]] && continue  # the gallery's index, not a study
  run "validate bad $(basename "$s")" 2 "$tool" validate "$s"
done
out=$(mktemp -d)
trap 'rm -rf "$log" "$out"' EXIT
# No boundary study: the smallest (tests/support/studies.cpp's) took > 4 min under ASan here.
for s in tests/cli/studies/feasibility_small.json tests/sanitize/montecarlo_tiny.json \
         tests/sanitize/worstcase_tiny.json; do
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
