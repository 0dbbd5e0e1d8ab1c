#!/usr/bin/python3
"""Plot of the study `work-precision`: error against wall time for every SPH scheme.

    postprocess/plot_work_precision.py RESULTS_DIR

reads RESULTS_DIR/summary.json and writes RESULTS_DIR/plots/work_precision.{png,pdf}: one panel per
flow, each scheme a line through its resolutions (log-log), the Pareto front (no run both faster and
more accurate) drawn over them, and each panel's title naming the reference its errors are against.
"""
import os
import sys

from plotting import plt, save
import rbc_results

REFERENCES = {
    "poiseuille": "start-up series at t = {time} s (L2 / U_max)",
    "contraction": "deal.II Q2/Q1 steady flow (L2 / U_throat)",
}


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    flows = summary["flows"]
    figure, axes = plt.subplots(1, len(flows), figsize=(6.5 * len(flows), 5), squeeze=False)
    for axis, (flow, data) in zip(axes[0], flows.items()):
        schemes = []
        for run in data["runs"]:
            if run["scheme"] not in schemes:
                schemes.append(run["scheme"])
        for scheme in schemes:
            runs = [r for r in data["runs"] if r["scheme"] == scheme and r["stable"]]
            if not runs:
                axis.plot([], [], "x", label=f"{scheme} (unstable)")
                continue
            line, = axis.loglog([r["wall_time_s"] for r in runs], [r["errors"]["L2"] for r in runs], "o-", ms=4,
                                lw=1, label=scheme)
            for r in runs:
                axis.annotate(str(r["resolution"]), (r["wall_time_s"], r["errors"]["L2"]), fontsize=6,
                              color=line.get_color(), xytext=(3, 3), textcoords="offset points")
        front = data["pareto_front"]
        axis.loglog([r["wall_time_s"] for r in front], [r["L2"] for r in front], "k-", lw=2.5, alpha=0.35,
                    label="Pareto front")
        time = summary["parameters"].get("poiseuille_time", "?")
        axis.set_title(f"{flow}: against the {REFERENCES.get(flow, 'reference').format(time=time)}", fontsize=9)
        axis.set_xlabel("wall time of the time stepping [s] (numbers: particles across)")
        axis.set_ylabel("L2 error relative to U_ref")
        axis.grid(alpha=0.3, which="both")
        axis.legend(fontsize=7)
    figure.suptitle(f"work-precision: {summary['threads']} threads", fontsize=9)
    save(figure, os.path.join(results, "plots"), "work_precision")
    print(f"plots in {os.path.join(results, 'plots')}: work_precision.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
