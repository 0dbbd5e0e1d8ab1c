#!/usr/bin/python3
"""Plot of the study `capsule-reference`: the immersed-boundary capsule on each mesh.

    postprocess/plot_capsule_reference.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and writes RESULTS_DIR/plots/capsule_reference.{png,pdf}: for each
parameter set, the contour at the end time on every mesh (each centred on the finest one's
centroid, so that the shapes are compared, not the places), and the capsule's velocity U_cell
against time on every mesh.
"""
import os
import sys

import numpy as np

from plotting import centroid, last_snapshot, plt, result_groups, save
import rbc_results


def main(results):
    with rbc_results.load(results) as f:
        sets = result_groups(f)
        figure, axes = plt.subplots(len(sets), 2, figsize=(12, 4 * len(sets)), squeeze=False)
        for row, name in enumerate(sets):
            meshes = sorted(f[name].keys(), key=lambda k: int(k[1:]))
            fx, fy = (last_snapshot(f[name][meshes[-1]])[c][()] for c in ("x", "y"))
            cx, cy = centroid(fx, fy)
            for mesh in meshes:
                g = f[name][mesh]
                x, y = (last_snapshot(g)[c][()] for c in ("x", "y"))
                mx, my = centroid(x, y)
                label = "%d cells across, %d markers" % (g.attrs["cells_across"], g.attrs["markers"])
                axes[row][0].plot(np.append(x, x[0]) - mx + cx, np.append(y, y[0]) - my + cy, "-", lw=1, label=label)
                axes[row][1].plot(g["time"][()] * 1e3, g["u_cell"][()] * 1e3, "-", label=label)
            axes[row][0].set_aspect("equal")
            axes[row][0].set_xlabel("x [m]")
            axes[row][0].set_ylabel("y [m]")
            axes[row][0].set_title("%s set: contours at t = %.3g s, centred on the finest" %
                                   (name, last_snapshot(f[name][meshes[-1]]).attrs["time_s"]), fontsize=9)
            axes[row][1].set_xlabel("t [ms]")
            axes[row][1].set_ylabel("U_cell [mm/s]")
            axes[row][1].set_title("%s set: the capsule's velocity" % name, fontsize=9)
            for axis in axes[row]:
                axis.grid(True, alpha=0.3)
                axis.legend(fontsize=7)
    figure.tight_layout()
    save(figure, os.path.join(results, "plots"), "capsule_reference")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_capsule_reference.py RESULTS_DIR")
    main(sys.argv[1])
