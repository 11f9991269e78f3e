#!/usr/bin/env bash
# The one instrumented build both CI jobs share (docs/ci.md): clang with ASan + UBSan and
# libFuzzer's coverage instrumentation (-DTUMBLEDOCK_FUZZ=ON) in build-sanitize/, so that the
# sanitizer job's test executables and the fuzz job's harnesses come from one compilation of the
# libraries instead of two (a GCC ASan build and a clang fuzz build took ≈ 16 min of a 2-core
# machine together). Builds the targets named on the command line. Used by scripts/sanitize.sh
# and scripts/fuzz.sh; idempotent (a second call with other targets reuses every object).
#   SANITIZE_BUILD_DIR=DIR    another build folder (default build-sanitize/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --with-fuzz
build=${SANITIZE_BUILD_DIR:-$root/build-sanitize}

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
                                         -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# -O1: ASan's recommended level (readable stacks, fast enough). -gline-tables-only: file:line in
# reports without full debug information (a third less compile time). NDEBUG as in the Release
# build: what is checked is the code that ships. No benchmarks; no MPI backend (what runs here
# never starts ranks, and Open MPI's own allocations would need suppressing).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DTUMBLEDOCK_FUZZ=ON -DTUMBLEDOCK_BUILD_TESTS=ON -DTUMBLEDOCK_BUILD_BENCH=OFF \
  -DTUMBLEDOCK_MPI=OFF "${launcher[@]}" >/dev/null
start=$SECONDS
cmake --build "$build" -j"$(nproc)" --target "$@"
echo "sanitized-build: $* in $((SECONDS - start)) s" >&2
