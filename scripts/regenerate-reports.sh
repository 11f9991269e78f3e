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
  # Relative paths: a report records its study file, which must not name this machine's clone.
  start=$SECONDS
  (cd "$root" && build/tumbledock run "studies/$study.json" --out "reports/$study" --quiet)
  echo "regenerate-reports: $study in $((SECONDS - start)) s" >&2
done
