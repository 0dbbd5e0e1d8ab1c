#!/usr/bin/env bash
# Runs the studies at their full defaults and regenerates the tables of docs/verification/ from
# their summary.json (postprocess/verification_tables.py):
#   bash scripts/verification_runs.sh RESULTS            every study but verify's quick variants
#   bash scripts/verification_runs.sh RESULTS STUDY ...  those studies only
# Each study goes to RESULTS/STUDY (its log to RESULTS/STUDY.log); a study that ends with a failed
# check (exit code 4) has written its results, and its table shows the verdict. The full set
# takes hours on 2 cores (the cell studies most of it); verify (every quick variant) is run too.
# RBC_STUDY names another rbc-study binary to run (default build/bin/rbc-study).
set -uo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ]; then
  echo "usage: $0 RESULTS [STUDY ...]" >&2
  exit 2
fi
results="$1"
shift
rbc_study="${RBC_STUDY:-build/bin/rbc-study}"
studies=("$@")
if [ ${#studies[@]} -eq 0 ]; then
  mapfile -t studies < <("$rbc_study" list | cut -d' ' -f1)
fi
mkdir -p "$results"
status=0
for study in "${studies[@]}"; do
  echo "verification_runs: $study"
  "$rbc_study" run "$study" --output "$results/$study" > "$results/$study.log" 2>&1
  code=$?
  echo "verification_runs: $study ended with exit code $code (log: $results/$study.log)"
  case $code in 0|4) ;; *) status=1 ;; esac
done
/usr/bin/python3 postprocess/verification_tables.py "$results" || true
exit $status
