#!/usr/bin/python3
"""Plots of the study `contraction-flow`: SPH against deal.II in the 15 -> 5 um contraction.

    postprocess/plot_contraction_flow.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and summary.json and writes to RESULTS_DIR/plots/:
  profiles.{png,pdf}      u and v across each compared section: the particles' velocity interpolated
                          at the section's Gauss points, every resolution, against the deal.II solution
  convergence.{png,pdf}   the field and profile L2 errors and the flow-rate difference against the
                          spacing, log-log, with a second-order guide
Each figure's title says what it is compared with.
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
    u_ref = summary["reference_velocity_m_per_s"]
    fem_unknowns = summary["reference"]["unknowns"]
    plots = os.path.join(results, "plots")
    reference = f"deal.II Taylor-Hood Q2/Q1 ({fem_unknowns} unknowns)"

    with data as h5:
        first = h5["sph"][f"n{runs[0]['throat_particles']:03d}"]["profiles"]
        sections = sorted(first.keys(), key=lambda k: int(k[1:]))
        figure, axes = plt.subplots(2, len(sections), figsize=(4.2 * len(sections), 6.5), squeeze=False)
        for column, section in enumerate(sections):
            for run in runs:
                group = h5["sph"][f"n{run['throat_particles']:03d}"]["profiles"][section]
                y = group["y"][:] * 1e6
                label = f"SPH, dx = {run['spacing_m'] * 1e6:g} um"
                axes[0][column].plot(group["u_sph"][:] / u_ref, y, ".-", ms=3, lw=0.8, label=label)
                axes[1][column].plot(group["v_sph"][:] / u_ref, y, ".-", ms=3, lw=0.8, label=label)
            axes[0][column].plot(group["u_fem"][:] / u_ref, y, "k-", lw=1.5, label="deal.II")
            axes[1][column].plot(group["v_fem"][:] / u_ref, y, "k-", lw=1.5, label="deal.II")
            x = group.attrs["x_m"] * 1e6
            axes[0][column].set_title(f"x = {x:g} um")
            axes[0][column].set_xlabel("u / U_ref")
            axes[1][column].set_xlabel("v / U_ref")
            for row in (0, 1):
                axes[row][column].set_ylabel("y [um]")
                axes[row][column].grid(alpha=0.3)
        axes[0][0].legend(fontsize=7)
        figure.suptitle(f"contraction-flow: velocity across the sections, SPH (MLS interpolation) vs {reference}; "
                        f"U_ref = {u_ref * 1e3:.3f} mm/s", fontsize=9)
        save(figure, plots, "profiles")

    spacing = np.array([r["spacing_m"] for r in runs]) * 1e6
    figure, axis = plt.subplots(figsize=(6, 4.5))
    axis.loglog(spacing, [r["field_errors"]["L2"] for r in runs], "o-", label="field L2 (every particle)")
    for k, x in enumerate(summary["reference"]["profile_x_m"]):
        axis.loglog(spacing, [r["profiles"][k]["L2"] for r in runs], "s--", ms=4, label=f"profile L2, x = {x * 1e6:g} um")
    axis.loglog(spacing, [abs(r["flow_rate_difference"]) for r in runs], "^-", label="|Q - Q_FE| / Q_FE (mean flux)")
    guide = [r["field_errors"]["L2"] for r in runs][0] * (spacing / spacing[0]) ** 2
    axis.loglog(spacing, guide, "k:", label="second order")
    axis.set_xlabel("particle spacing dx [um]")
    axis.set_ylabel("error relative to U_ref (or Q_FE)")
    axis.grid(alpha=0.3, which="both")
    axis.legend(fontsize=7)
    axis.set_title(f"contraction-flow: SPH against {reference}", fontsize=9)
    save(figure, plots, "convergence")
    print(f"plots in {plots}: profiles.png, convergence.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
