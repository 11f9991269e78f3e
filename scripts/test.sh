#!/usr/bin/env bash
# The whole test suite on a fresh machine (what CI runs): install dependencies (with the browser
# the HTML report check needs), build, run every test with ctest; then the ASan + UBSan job
# (scripts/sanitize.sh) and the fuzz job (scripts/fuzz.sh), which share one instrumented clang
# build (scripts/sanitized-build.sh). docs/ci.md says what each runs and how long it takes.
# TUMBLEDOCK_SANITIZE_JOB=0 or TUMBLEDOCK_FUZZ_JOB=0 leaves a job out (a quick local check; CI
# runs both). All jobs run even when one fails; any failure fails the suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --with-browser
start=$SECONDS
"$root/scripts/build.sh"
echo "test: build $((SECONDS - start)) s" >&2
failed=()
start=$SECONDS
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" --timeout 900) || failed+=(ctest)
echo "test: ctest $((SECONDS - start)) s" >&2
if [[ "${TUMBLEDOCK_SANITIZE_JOB:-1}" != 0 ]]; then
  start=$SECONDS
  "$root/scripts/sanitize.sh" || failed+=(sanitize)
  echo "test: sanitize job $((SECONDS - start)) s" >&2
fi
if [[ "${TUMBLEDOCK_FUZZ_JOB:-1}" != 0 ]]; then
  start=$SECONDS
  "$root/scripts/fuzz.sh" || failed+=(fuzz)
  echo "test: fuzz job $((SECONDS - start)) s" >&2
fi
if ((${#failed[@]})); then
  echo "test: failed: ${failed[*]}" >&2
  exit 1
fi
