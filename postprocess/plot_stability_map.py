#!/usr/bin/python3
"""Plot of the study `stability-map`: where the SPH solver breaks.

    postprocess/plot_stability_map.py RESULTS_DIR

reads RESULTS_DIR/summary.json and writes RESULTS_DIR/plots/stability_map.{png,pdf}: one panel per
sweep (flow and swept quantity), the time-step factor (the step over the smallest stability bound)
against the swept value, each point a green dot when the run went through and otherwise a marker
whose colour names the run-time check that stopped it; the largest stable factor of each value is
joined by a line (the stability boundary).
"""
import os
import sys

from plotting import plt, save
import rbc_results

CHECK_COLOURS = {
    "non-finite": "black", "speed": "tab:red", "density": "tab:orange", "out of domain": "tab:purple",
    "membrane crossing": "tab:brown", "leak": "tab:pink", "implicit viscosity": "tab:gray", "other": "tab:olive",
}
LOG_AXES = {"mach", "reynolds", "spring_constant"}


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    sweeps = summary["sweeps"]
    columns = min(3, len(sweeps))
    rows = (len(sweeps) + columns - 1) // columns
    figure, axes = plt.subplots(rows, columns, figsize=(5 * columns, 4 * rows), squeeze=False)
    for axis in axes.flat[len(sweeps):]:
        axis.set_visible(False)
    for axis, sweep in zip(axes.flat, sweeps):
        seen = set()
        for point in sweep["points"]:
            if point["stable"]:
                label = "stable" if "stable" not in seen else None
                axis.plot(point["value"], point["time_step_factor"], "o", color="tab:green", ms=6, label=label)
                seen.add("stable")
            else:
                check = point["check"]
                label = check if check not in seen else None
                axis.plot(point["value"], point["time_step_factor"], "x", color=CHECK_COLOURS.get(check, "tab:olive"),
                          ms=8, mew=2, label=label)
                seen.add(check)
        boundary = sweep["largest_stable_factor"]
        axis.plot([b["value"] for b in boundary], [b["factor"] for b in boundary], "-", color="tab:green", lw=1,
                  alpha=0.6)
        if sweep["axis"] in LOG_AXES:
            axis.set_xscale("log")
        unit = f" [{sweep['unit']}]" if sweep["unit"] else ""
        axis.set_xlabel(sweep["axis"].replace("_", " ") + unit)
        axis.set_ylabel("time step / stability bound")
        axis.set_title(f"{sweep['flow']}: time-step factor against {sweep['axis'].replace('_', ' ')}\n"
                       "(no reference: stable, or the run-time check that stopped it)", fontsize=9)
        axis.legend(fontsize=7)
        axis.grid(True, which="both", alpha=0.3)
    figure.tight_layout()
    save(figure, os.path.join(results, "plots"), "stability_map")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
