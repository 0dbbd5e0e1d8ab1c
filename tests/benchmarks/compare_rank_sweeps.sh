#!/usr/bin/env bash
# Study sweeps over MPI ranks, measured: each study run on one rank with two
# OpenMP threads and on two ranks with one thread each (the two ways to use this machine's two
# cores), alternately, in this one invocation (the machine is shared: ratios, not absolute
# figures); the whole command's wall time of each, and whether the two summaries agree (but for
# wall times, threads and ranks) and results.h5 is the same file content.
#   bash tests/benchmarks/compare_rank_sweeps.sh [STUDY[:ARGUMENTS] ...]   (from the repo root)
# Default: stability-map, parachute-stiffness --quick, poiseuille-convergence.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="$here/../../build/bin/rbc-study"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=("stability-map" "parachute-stiffness:--quick" "poiseuille-convergence")
seconds() { local start end; start=$(date +%s.%N); "$@" > "$work/log" 2>&1; end=$(date +%s.%N);
            awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f", b - a}'; }
printf '%-40s %14s %14s %8s  %s\n' "study" "1 rank x 2 [s]" "2 ranks x 1 [s]" "ratio" "same results"
for c in "${cases[@]}"; do
  study="${c%%:*}"; arguments=""; [ "$c" != "$study" ] && arguments="${c#*:}"
  # shellcheck disable=SC2086
  one=$(seconds "$bin" run "$study" $arguments --threads 2 --no-plots --output "$work/one")
  # shellcheck disable=SC2086
  two=$(seconds mpirun -np 2 "$bin" run "$study" $arguments --threads 1 --no-plots --output "$work/two")
  same=$(/usr/bin/python3 - "$work/one" "$work/two" <<'PY'
import json, sys, h5py, numpy as np
varying = {"wall_time_s", "pair_interactions_per_s", "particle_steps_per_s", "particle_steps_per_second",
           "threads", "ranks"}
def strip(x):
    if isinstance(x, dict): return {k: strip(v) for k, v in x.items() if k not in varying}
    if isinstance(x, list): return [strip(v) for v in x]
    return x
a, b = (json.load(open(d + "/summary.json")) for d in sys.argv[1:3])
fa, fb = (h5py.File(d + "/results.h5") for d in sys.argv[1:3])
names = []
fa.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
same_h5 = all(n in fb and np.array_equal(fa[n][()], fb[n][()], equal_nan=fa[n].dtype.kind == "f") for n in names)
print("summary %s, results.h5 %s (%d datasets)" % ("yes" if strip(a) == strip(b) else "NO",
                                                    "yes" if same_h5 else "NO", len(names)))
PY
)
  printf '%-40s %14s %14s %8s  %s\n' "$study $arguments" "$one" "$two" \
    "$(awk -v a="$one" -v b="$two" 'BEGIN {printf "%.2f", a / b}')" "$same"
  rm -rf "$work/one" "$work/two"
done
