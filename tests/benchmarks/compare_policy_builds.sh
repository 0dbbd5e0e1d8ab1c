#!/usr/bin/env bash
# "Skip what a scene doesn't need", measured: the fluid-only Poiseuille scene
# through the general SPH core and through a core with only its policies compiled in, run
# alternately ROUNDS times in this one invocation (the machine is shared: ratios, not absolute
# figures), the median particle-steps/s of each and the general core's cost over the other.
#   bash tests/benchmarks/compare_policy_builds.sh [ACROSS [SECONDS [ROUNDS]]]   (from the repo root)
set -euo pipefail
across="${1:-100}"; seconds="${2:-3}"; rounds="${3:-7}"
bin="$(dirname "$0")/../../build/bin"
general=(); only=()
for ((k = 0; k < rounds; ++k)); do
  general+=("$("$bin/sph-policy-cost-general" "$across" "$seconds" | awk '{print $4}')")
  only+=("$("$bin/sph-policy-cost-only" "$across" "$seconds" | awk '{print $4}')")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
best() { printf '%s\n' "$@" | sort -g | tail -1; }
mg="$(median "${general[@]}")"; mo="$(median "${only[@]}")"
bg="$(best "${general[@]}")"; bo="$(best "${only[@]}")"
echo "particles across: $across, $seconds s per measurement, $rounds rounds, OMP_NUM_THREADS=${OMP_NUM_THREADS:-all}"
echo "general core:        ${general[*]}"
echo "                     median $mg, best $bg particle-steps/s"
echo "policies-only core:  ${only[*]}"
echo "                     median $mo, best $bo particle-steps/s"
# The general core's cost: how much longer a particle-step takes through it.
awk -v g="$mg" -v o="$mo" -v bg="$bg" -v bo="$bo" \
  'BEGIN {printf "general core costs %+.1f%% (medians), %+.1f%% (best of each) over the policies-only build\n", 100 * (o / g - 1), 100 * (bo / bg - 1)}'
