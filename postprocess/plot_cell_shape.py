#!/usr/bin/python3
"""Plot of the study `cell-shape`: SPH contours against the immersed-boundary capsule.

    postprocess/plot_cell_shape.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and writes RESULTS_DIR/plots/cell_shape.{png,pdf}: for each parameter
set, the contours at the end time, the capsule's and every SPH spacing's (each centred on the
capsule's centroid: the shapes are compared, not the places), and the symmetric Hausdorff distance
to the capsule against time for every spacing, beside the spacing itself.
"""
import os
import sys

import numpy as np

from plotting import centroid, last_snapshot, plt, save
import rbc_results


def closed(x, y):
    return np.append(x, x[0]), np.append(y, y[0])


def main(results):
    with rbc_results.load(results) as f:
        capsules = sorted(f["capsule"].keys())
        figure, axes = plt.subplots(len(capsules), 2, figsize=(13, 4.5 * len(capsules)), squeeze=False,
                                   gridspec_kw={"width_ratios": [1, 1.4]})
        for row, capsule in enumerate(capsules):
            set_name = capsule.rsplit("_c", 1)[0]
            reference = last_snapshot(f["capsule"][capsule])
            rx, ry = reference["x"][()], reference["y"][()]
            cx, cy = centroid(rx, ry)
            runs = sorted((k for k in f["comparison"].keys() if k.startswith(set_name + "_dx")),
                          key=lambda k: -f["comparison"][k].attrs["spacing_m"])
            for run in runs:
                spacing = f["comparison"][run].attrs["spacing_m"]
                snapshot = last_snapshot(f[run]["contours"])
                x, y = snapshot["x"][()], snapshot["y"][()]
                mx, my = centroid(x, y)
                label = "SPH, dx = %.3g um" % (spacing * 1e6)
                axes[row][0].plot(*(v * 1e6 for v in closed(x - mx + cx, y - my + cy)), "-", lw=1, label=label)
                c = f["comparison"][run]
                line, = axes[row][1].plot(c["time"][()] * 1e3, c["hausdorff_to_capsule"][()] * 1e6, "o-", label=label)
                axes[row][1].axhline(spacing * 1e6, color=line.get_color(), ls=":", lw=0.8)
            axes[row][0].plot(*(v * 1e6 for v in closed(rx, ry)), "k--", lw=1.5,
                              label="capsule (deal.II), %d cells across" % f["capsule"][capsule].attrs["cells_across"])
            axes[row][0].set_aspect("equal")
            axes[row][0].set_xlabel("x [um]")
            axes[row][0].set_ylabel("y [um]")
            axes[row][0].set_title("%s set: contours at t = %.3g s, centred on the capsule's" %
                                   (set_name, reference.attrs["time_s"]), fontsize=9)
            axes[row][1].set_xlabel("t [ms]")
            axes[row][1].set_ylabel("Hausdorff distance to the capsule [um]")
            axes[row][1].set_title("%s set: SPH against the capsule (dotted: one spacing)" % set_name, fontsize=9)
            for axis in axes[row]:
                axis.grid(True, alpha=0.3)
            axes[row][0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
            axes[row][1].legend(fontsize=7)
    figure.tight_layout()
    save(figure, os.path.join(results, "plots"), "cell_shape")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_cell_shape.py RESULTS_DIR")
    main(sys.argv[1])
