#!/usr/bin/python3
"""Plot of the study `bench`: throughput of the SPH step.

    postprocess/plot_bench.py RESULTS_DIR

reads RESULTS_DIR/summary.json (bench writes its measurements there, no results.h5) and writes
RESULTS_DIR/plots/bench.{png,pdf}: the median time per particle-step against the particle count
for each scene and thread count, with the spread of the repeated measurements as error bars (the
flatness is the ratio of the largest to the smallest on one line), and the speedup
of the most threads over the fewest as bench reports it (the median over the repeats of the ratio
of each repeat's back-to-back pair), beside that of as many independent copies as threads, one
thread each (open markers: what the cores give for work that shares nothing), and, when bench
measured it (thread_splits = measured,equal), that of the threads split into equal ranges instead
of ranges sized by their measured speeds (crosses, dashed).
"""
import os
import sys

import numpy as np

from plotting import plt, save
import rbc_results


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    # the independent copies (bench's ceiling for the speedup) apart from the thread counts
    copies = [m for m in summary["measurements"] if m.get("independent_copies", 0) > 0]
    # and the equal split (a diagnostic beside the solver's measured split)
    equal = [m for m in summary["measurements"] if m.get("thread_split") == "equal"]
    measurements = [m for m in summary["measurements"]
                    if m.get("independent_copies", 0) == 0 and m.get("thread_split") != "equal"]
    scenes = sorted({m["scene"] for m in measurements})
    threads = sorted({m["threads"] for m in measurements})
    figure, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    markers = {"channel": "o-", "parachute": "s", "parachute_implicit": "^"}
    for scene in scenes:
        for t in threads:
            rows = sorted((m for m in measurements if m["scene"] == scene and m["threads"] == t),
                          key=lambda m: m["particles"])
            if not rows:
                continue
            n = np.array([m["particles"] for m in rows], dtype=float)
            ns = np.array([1e9 / m["median_particle_steps_per_s"] for m in rows])
            low = ns - np.array([1e9 / max(m["particle_steps_per_s"]) for m in rows])
            high = np.array([1e9 / min(m["particle_steps_per_s"]) for m in rows]) - ns
            axes[0].errorbar(n, ns, yerr=[low, high], fmt=markers.get(scene, "o-"), capsize=3,
                             label="%s, %d thread%s" % (scene, t, "" if t == 1 else "s"))
        if len(threads) > 1:
            most = sorted((m for m in measurements if m["scene"] == scene and m["threads"] == threads[-1]),
                          key=lambda m: m["particles"])
            n = [m["particles"] for m in most]
            speedup = [m["speedup_over_fewest_threads"] for m in most]  # bench's own figure (summary.json)
            line, = axes[1].plot(n, speedup, markers.get(scene, "o-"), label=scene)
            split = sorted((m for m in equal if m["scene"] == scene and m["threads"] == threads[-1]),
                           key=lambda m: m["particles"])
            if split:
                axes[1].plot([m["particles"] for m in split], [m["speedup_over_fewest_threads"] for m in split],
                             "x--", color=line.get_color(), label="%s: equal split" % scene)
            ceiling = sorted((m for m in copies if m["scene"] == scene), key=lambda m: m["particles"])
            if ceiling:
                axes[1].plot([m["particles"] for m in ceiling], [m["speedup_over_fewest_threads"] for m in ceiling],
                             markers.get(scene, "o-").replace("-", ""), mfc="none", ls=":", color=line.get_color(),
                             label="%s: %d independent copies" % (scene, ceiling[0]["independent_copies"]))
    axes[0].set_xscale("log")
    axes[0].set_xlabel("particles")
    axes[0].set_ylabel("ns per particle-step")
    axes[0].set_title("time per particle-step (median; bars: fastest and slowest repeat)", fontsize=9)

    axes[1].set_xscale("log")
    if len(threads) > 1:
        axes[1].axhline(threads[-1] / threads[0], color="grey", lw=0.8, ls="--", label="ideal")
    axes[1].set_xlabel("particles")
    axes[1].set_ylabel("speedup, %d over %d thread(s)" % (threads[-1], threads[0]))
    axes[1].set_title("thread scaling (median over the repeats of back-to-back pairs)", fontsize=9)
    for axis in axes:
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=7)
    figure.tight_layout()
    save(figure, os.path.join(results, "plots"), "bench")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
