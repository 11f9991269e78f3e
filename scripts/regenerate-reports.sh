#!/usr/bin/env bash
# Regenerates every committed report under reports/ from the studies (needs a build).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
for study in uncontrolled-drift paper-nominal paper-cylinder-nominal \
             paper-spherical-montecarlo paper-cylinder-montecarlo paper-inertia-ratio-sweep \
             feasibility-paper-debris \
             worstcase-spherical worstcase-cylinder design-r sizing-paper-debris \
             paper-acceptable-area boundary-cylinder; do
  "$root/build/tumbledock" run "$root/studies/$study.json" --out "$root/reports/$study" --quiet
done
