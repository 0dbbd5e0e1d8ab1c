#!/usr/bin/python3
"""Plots of the cell studies: `parachute`, `parachute-stiffness`, `parachute-density-ratio`,
`parachute-viscosity-ratio`, `contraction`.

    postprocess/plot_cell_runs.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and writes to RESULTS_DIR/plots/:
  contours.{png,pdf}     each run's membrane at its snapshot times (thesis figs. 4-8, 4-10, 4-12,
                         4-14, 4-17), centred on the channel's axis, shifted along x by time
  diagnostics.{png,pdf}  each run's U_cell / U_mean, deformation index (extents) and area and
                         perimeter drift against time
The reference of these studies is the thesis's figures (shapes) and the cell's own rest shape
(drifts); the mesh-based reference for the shape is `cell-shape`.
"""
import os
import sys

from plotting import plt, save
import rbc_results


def main(results):
    plots = os.path.join(results, "plots")
    with rbc_results.load(results) as h5:
        runs = [name for name in h5.keys() if "contours" in h5[name]]
        figure, axes = plt.subplots(1, len(runs), figsize=(3.4 * len(runs) + 0.6, 4.8), squeeze=False)
        for axis, run in zip(axes[0], runs):
            contours = h5[run]["contours"]
            for key in sorted(contours.keys(), key=lambda k: int(k[1:])):
                c = contours[key]
                x, y = list(c["x"][:] * 1e6), list(c["y"][:] * 1e6)
                axis.plot(x + x[:1], y + y[:1], "-", lw=1, label=f"{c.attrs['time_s'] * 1e3:g} ms")
            axis.set_aspect("equal")
            axis.set_title(run, fontsize=8)
            axis.set_ylabel("y [um]")
            axis.set_xlabel("x [um] (flow to +x)")
            axis.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=3)
        figure.suptitle("membrane contours at the snapshot times (SPH; compare thesis figs. 4-8 ... 4-17)", fontsize=9)
        save(figure, plots, "contours")

        figure, axes = plt.subplots(1, 3, figsize=(13, 3.8))
        for run in runs:
            d = h5[run]["diagnostics"]
            t = d["time"][:] * 1e3
            axes[0].plot(t, d["velocity_ratio"][:], label=run)
            axes[1].plot(t, d["di_extents"][:], label=run)
            axes[2].plot(t, d["area_drift"][:], label=f"{run}: area")
            axes[2].plot(t, d["perimeter_drift"][:], "--", label=f"{run}: perimeter")
        for axis, label in zip(axes, ("U_cell / U_mean", "DI (extent along / across the flow)",
                                      "drift against the rest shape")):
            axis.set_xlabel("t [ms]")
            axis.set_ylabel(label)
            axis.grid(alpha=0.3)
        axes[0].legend(fontsize=6)
        axes[2].legend(fontsize=5)
        save(figure, plots, "diagnostics")
    print(f"plots in {plots}: contours.png, diagnostics.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
