#!/usr/bin/python3
"""Plots of the study `suspension`: red cells at a hematocrit in a straight channel.

    postprocess/plot_suspension.py RESULTS_DIR

reads RESULTS_DIR/summary.json and results.h5 and writes to RESULTS_DIR/plots/
- suspension_time_TAG.{png,pdf}: the relative apparent viscosity, H_T / H_D and the cell-free layer
  against time, the averaging windows shaded with each window's mean, and the in-vitro values of
  a tube of the channel's width at the run's discharge hematocrit (Pries et al. 1992, 1990) dashed;
- suspension_cells_TAG.{png,pdf}: every cell's membrane at the end of the run in the channel.
"""
import sys

import numpy as np

from plotting import plt, save
import rbc_results


def main(results):
    r = rbc_results.load(results)
    summary = r.summary
    for run in summary["runs"]:
        tag = run["tag"]
        d = r[f"{tag}/diagnostics"]
        t = np.asarray(d["time"]) * 1e3
        steady, vitro = run["steady"], run["in_vitro"]
        panels = [("relative_viscosity", "mu_rel = Q_plasma / Q", 1.0, vitro["relative_viscosity_pries_1992"]),
                  ("tube_over_discharge", "H_T / H_D", 1.0, vitro["tube_over_discharge_pries_1990"]),
                  ("cell_free_layer", "cell-free layer [um]", 1e6, None)]
        figure, axes = plt.subplots(len(panels), 1, figsize=(7, 7), sharex=True)
        for axis, (name, label, scale, law) in zip(axes, panels):
            if name == "tube_over_discharge":
                values = np.asarray(d["tube_hematocrit"]) / np.asarray(d["discharge_hematocrit"])
            else:
                values = np.asarray(d[name]) * scale
            shown = t > 0.0  # at rest the flow rate is 0 and the ratios are not defined
            axis.plot(t[shown], values[shown], lw=1, color="C0")
            windows = steady[name]["window_means"]
            start = steady[name]["from_s"] * 1e3
            length = (t[-1] - start) / len(windows)
            for k, mean in enumerate(windows):
                a = start + k * length
                axis.axvspan(a, a + length, color="C1" if k % 2 else "C2", alpha=0.12)
                axis.plot([a, a + length], [mean * scale] * 2, color="C3", lw=2)
            if law is not None:
                axis.axhline(law, color="gray", ls="--", label=f"tube of {run['width_m'] * 1e6:g} um, in vitro")
                axis.legend(fontsize=8)
            axis.set_ylabel(label)
        axes[0].set_title(f"{tag}: {run['cells']} cells, H_T {run['hematocrit']:.3f}, "
                          f"{run['width_m'] * 1e6:g} x {run['period_m'] * 1e6:g} um (windows shaded, their means red)")
        axes[-1].set_xlabel("t [ms]")
        save(figure, f"{results}/plots", f"suspension_time_{tag}")

        contours = r[f"{tag}/final_contours"]
        group = r[tag]
        lower, width, period = group.attrs["lower_wall_m"], run["width_m"], run["period_m"]
        figure, axis = plt.subplots(figsize=(10, 10 * width / period + 0.8))
        for name, c in contours.items():
            x = np.asarray(c["x"]) * 1e6
            y = np.asarray(c["y"]) * 1e6
            shift = np.floor(x.mean() / (period * 1e6)) * period * 1e6  # the image whose centre is in the period
            for image in (-period * 1e6, 0.0, period * 1e6):  # a cell across the seam shows at both ends
                axis.fill(np.append(x, x[0]) - shift + image, np.append(y, y[0]), color="C3", alpha=0.5, lw=0.8,
                          ec="darkred")
        for y in (lower, lower + width):
            axis.axhline(y * 1e6, color="black", lw=1.5)
        axis.set_xlim(0.0, period * 1e6)
        axis.set_aspect("equal")
        axis.set_xlabel("x [um]")
        axis.set_ylabel("y [um]")
        axis.set_title(f"{tag} at t = {contours.attrs['time_s'] * 1e3:.3g} ms (flow to the right)")
        save(figure, f"{results}/plots", f"suspension_cells_{tag}")


if __name__ == "__main__":
    main(sys.argv[1])
