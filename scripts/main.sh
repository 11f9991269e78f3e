#!/usr/bin/env bash
# The main job on a fresh machine: install dependencies, build, run the default study.
# Extra arguments go to `tumbledock run` (e.g. a study file, --out DIR).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root"
exec "$root/build/tumbledock" run "$@"
