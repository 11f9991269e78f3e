#!/usr/bin/env bash
# Regenerates every committed report under reports/ from the studies (needs a build). The list
# of studies is scripts/report-studies.txt (shared with scripts/check-reports.sh, which checks
# that they reproduce).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
mapfile -t studies < <(awk '!/^#/ && NF {print $1}' "$root/scripts/report-studies.txt")
for study in "${studies[@]}"; do
  # Relative paths: a report records its study file, which must not name this machine's clone.
  start=$SECONDS
  (cd "$root" && build/tumbledock run "studies/$study.json" --out "reports/$study" --quiet)
  echo "regenerate-reports: $study in $((SECONDS - start)) s" >&2
done
