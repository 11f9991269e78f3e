#!/usr/bin/env bash
# The whole test suite on a fresh machine: install dependencies (with the browser the HTML
# report check needs), build, and run every test with ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --with-browser
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)" --timeout 900
