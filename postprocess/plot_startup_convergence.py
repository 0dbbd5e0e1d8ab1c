#!/usr/bin/python3
"""Plots of the studies `poiseuille-convergence` and `couette-convergence`.

    postprocess/plot_startup_convergence.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and summary.json and writes to RESULTS_DIR/plots/:
  profiles.{png,pdf}      every fluid particle's u at each comparison time (finest resolution)
                          against the series solution at the same heights
  convergence.{png,pdf}   L2 and Linf against particles across at each comparison time, log-log,
                          with a second-order guide
"""
import os
import sys

import numpy as np

from plotting import plt, save
import rbc_results


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    runs = summary["runs"]
    scene = runs[0]["scene"]
    u_ref = summary["reference_velocity_m_per_s"]
    plots = os.path.join(results, "plots")
    finest = max(r["resolution"] for r in runs)
    with data as h5:
        group = h5[scene][f"n{finest:03d}"]
        figure, axis = plt.subplots(figsize=(5.5, 4.5))
        for key in sorted((k for k in group.keys() if k[0] == "t" and k[1:].isdigit()), key=lambda k: int(k[1:])):
            t = group[key]
            y = t["y"][:]
            order = np.argsort(y)
            line, = axis.plot(t["u_exact"][:][order] / u_ref, y[order] * 1e3, "-", lw=1)
            axis.plot(t["u_sph"][:] / u_ref, y * 1e3, ".", ms=2, color=line.get_color(), label=f"t = {t.attrs['time_s']:g} s")
        axis.set_xlabel("u / U_ref")
        axis.set_ylabel("y [mm]")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7)
        axis.set_title(f"{scene}: SPH ({finest} across, dots) vs {summary['reference']} (lines)", fontsize=8)
        save(figure, plots, "profiles")

    n = np.array([r["resolution"] for r in runs], dtype=float)
    figure, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for k, entry in enumerate(runs[0]["errors"]):
        for axis, norm in zip(axes, ("L2", "Linf")):
            axis.loglog(n, [r["errors"][k][norm] for r in runs], "o-", ms=4, label=f"t = {entry['time']:g} s")
    for axis, norm in zip(axes, ("L2", "Linf")):
        first = runs[0]["errors"][0][norm]
        axis.loglog(n, first * (n / n[0]) ** -2.0, "k:", label="second order")
        axis.set_xlabel("particles across the channel")
        axis.set_ylabel(f"{norm} / U_ref")
        axis.grid(alpha=0.3, which="both")
        axis.legend(fontsize=7)
        axis.set_title(f"{scene}: {norm} against the series solution", fontsize=9)
    save(figure, plots, "convergence")
    print(f"plots in {plots}: profiles.png, convergence.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
