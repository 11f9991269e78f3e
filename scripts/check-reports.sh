#!/usr/bin/env bash
# Regression check of the committed reports: regenerates each named study (default: every one
# in scripts/report-studies.txt) into a temporary folder exactly as scripts/regenerate-reports.sh
# does (from the repository root, relative study path, --quiet) and compares it with
# reports/<name>/ by build/report_compare (tests/reports/report_compare.h: every number of
# report.json, the *.jsonl, *.csv and *.dat files within 1e-12 relative). Prints one line per
# study and exits 1 if any study mismatches or fails to run. All 13 take about 35 minutes on
# two cores; a refactor must pass it before it lands (reports/README.md).
#
#   scripts/check-reports.sh [options] [study ...]
#     --no-build       do not run scripts/build.sh (the two programs must exist)
#     --build-dir DIR  where tumbledock and report_compare are (default: build/)
#     --threads N      pass --threads N to each run (default: none, all cores, as
#                      regenerate-reports.sh; the results do not depend on it)
#     --out DIR        regenerate into DIR/<study>/ and keep it (default: a temporary folder,
#                      deleted when every study passed)
#     --reports DIR    the committed reports to compare with (default: reports/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
list="$root/scripts/report-studies.txt"

build=1
build_dir="$root/build"
threads=()
out=""
committed="$root/reports"
requested=()
while (($#)); do
  case "$1" in
    --no-build) build=0 ;;
    --build-dir) build_dir=$(cd "$2" && pwd); shift ;;
    --threads) threads=(--threads "$2"); shift ;;
    --out) out="$2"; shift ;;
    --reports) committed=$(cd "$2" && pwd); shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    -*) echo "check-reports: unknown option $1" >&2; exit 2 ;;
    *) requested+=("$1") ;;
  esac
  shift
done

mapfile -t known < <(awk '!/^#/ && NF {print $1}' "$list")
if ((${#requested[@]} == 0)); then requested=("${known[@]}"); fi
for study in "${requested[@]}"; do
  if [[ ! " ${known[*]} " == *" $study "* ]]; then
    echo "check-reports: $study is not a committed report (the list: $list)" >&2
    exit 2
  fi
done

if ((build)); then
  "$root/scripts/build.sh"
fi
tool="$build_dir/tumbledock"
compare="$build_dir/report_compare"
for program in "$tool" "$compare"; do
  if [[ ! -x "$program" ]]; then
    echo "check-reports: $program not built (report_compare needs TUMBLEDOCK_BUILD_TESTS=ON)" >&2
    exit 2
  fi
done

keep=1
if [[ -z "$out" ]]; then
  out=$(mktemp -d "${TMPDIR:-/tmp}/check-reports.XXXXXX")
  keep=0
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)

failed=0
total_start=$(date +%s.%N)
for study in "${requested[@]}"; do
  rm -rf "${out:?}/$study"
  log="$out/$study.compare.txt"
  start=$(date +%s.%N)
  # As scripts/regenerate-reports.sh: from the root, relative study path (a report records it).
  if ! (cd "$root" && "$tool" run "studies/$study.json" --out "$out/$study" --quiet "${threads[@]}") \
      >"$out/$study.run.txt" 2>&1; then
    seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
    echo "check-reports: $study FAILED to run ($seconds s), output in $out/$study.run.txt"
    sed 's/^/  /' "$out/$study.run.txt" | tail -n 20
    failed=$((failed + 1))
    continue
  fi
  run_end=$(date +%s.%N)
  status=0
  "$compare" "$committed/$study" "$out/$study" >"$log" 2>&1 || status=$?
  seconds=$(awk -v a="$start" -v b="$run_end" 'BEGIN {printf "%.1f", b - a}')
  if ((status == 0)); then
    echo "check-reports: $study ok ($seconds s)"
  else
    n=$(grep -c '^  ' "$log" || true)
    count=$(sed -n 's/^report_compare: .*: \([0-9]*\) mismatches.*/\1/p' "$log")
    echo "check-reports: $study ${count:-?} mismatches ($seconds s), full list in $log"
    head -n 40 "$log"
    if ((n > 40)); then echo "  ... ($n in all)"; fi
    failed=$((failed + 1))
  fi
done
total=$(awk -v a="$total_start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.0f", b - a}')

if ((failed)); then
  echo "check-reports: $failed of ${#requested[@]} studies differ from reports/ ($total s); outputs kept in $out"
  exit 1
fi
echo "check-reports: all ${#requested[@]} studies reproduce their committed reports ($total s)"
if ((!keep)); then rm -rf "$out"; fi
