#!/usr/bin/python3
"""Plots of the study `startup-comparison`: SPH start-up flows against SUNDIALS.

    postprocess/plot_startup_comparison.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and summary.json and writes to RESULTS_DIR/plots/:
  profiles.{png,pdf}   per case, every fluid particle's u (finest resolution) at each comparison time
                       against the SUNDIALS-integrated reference at the same heights
  errors.{png,pdf}     per case, the L2 error against time for each resolution
"""
import os
import sys

import numpy as np

from plotting import plt, save
import rbc_results


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    cases = list(dict.fromkeys(r["case"] for r in summary["runs"]))
    plots = os.path.join(results, "plots")
    with data as h5:
        figure, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 4.2), squeeze=False)
        for axis, case in zip(axes[0], cases):
            finest = max(r["resolution"] for r in summary["runs"] if r["case"] == case)
            group = h5[case][f"n{finest:03d}"]
            u_ref = summary["references"][case]["reference_velocity_m_per_s"]
            for key in sorted((k for k in group.keys() if k[0] == "t" and k[1:].isdigit()), key=lambda k: int(k[1:])):
                t = group[key]
                y = t["y"][:]
                order = np.argsort(y)
                line, = axis.plot(t["u_reference"][:][order] / u_ref, y[order] * 1e3, "-", lw=1)
                axis.plot(t["u_sph"][:] / u_ref, y * 1e3, ".", ms=2, color=line.get_color(),
                          label=f"t = {t.attrs['time_s']:g} s")
            axis.set_title(f"{case}: SPH ({finest} across, dots) vs SUNDIALS (lines)", fontsize=8)
            axis.set_xlabel("u / U_ref")
            axis.set_ylabel("y [mm]")
            axis.grid(alpha=0.3)
            axis.legend(fontsize=6)
        save(figure, plots, "profiles")

    figure, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 3.8), squeeze=False)
    for axis, case in zip(axes[0], cases):
        for run in (r for r in summary["runs"] if r["case"] == case):
            axis.semilogy([e["time"] for e in run["errors"]], [e["L2"] for e in run["errors"]], "o-", ms=3,
                          label=f"{run['resolution']} across")
        axis.set_title(f"{case}: L2 against SUNDIALS (CVODE, spectral elements)", fontsize=8)
        axis.set_xlabel("t [s]")
        axis.set_ylabel("L2 / U_ref")
        axis.grid(alpha=0.3, which="both")
        axis.legend(fontsize=7)
    save(figure, plots, "errors")
    print(f"plots in {plots}: profiles.png, errors.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
