#!/usr/bin/env bash
# The whole test suite on a fresh machine: install dependencies (with the browser the HTML
# report check needs), build, run every test with ctest. Opt-in: with TUMBLEDOCK_FUZZ_JOB=1 the
# fuzz job (scripts/fuzz.sh), with TUMBLEDOCK_SANITIZE_JOB=1 the ASan + UBSan job
# (scripts/sanitize.sh): neither has been measured on a dedicated CI machine yet, and together
# they would exceed CI's time budget (docs/ci.md: what each runs and how long it took here). All
# requested jobs run even when one fails; any failure fails the suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --with-browser
"$root/scripts/build.sh"
failed=()
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" --timeout 900) || failed+=(ctest)
if [[ "${TUMBLEDOCK_FUZZ_JOB:-0}" == 1 ]]; then
  "$root/scripts/fuzz.sh" || failed+=(fuzz)
fi
if [[ "${TUMBLEDOCK_SANITIZE_JOB:-0}" == 1 ]]; then
  "$root/scripts/sanitize.sh" || failed+=(sanitize)
fi
if ((${#failed[@]})); then
  echo "test: failed: ${failed[*]}" >&2
  exit 1
fi
