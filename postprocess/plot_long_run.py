#!/usr/bin/python3
"""Plot of the study `long-run`: what must not drift over a million steps.

    postprocess/plot_long_run.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and box.h5 and writes RESULTS_DIR/plots/long_run.{png,pdf}: against
the step, the total momentum over the series' steady momentum, the fluid's volume drift
and the periodic box's momentum drift, the error against the start-up series, and the resident
memory of the process.
"""
import os
import sys

import numpy as np

from plotting import plt, save
import rbc_results


def main(results):
    with rbc_results.load(results) as f:
        g = f["poiseuille"]
        steps = g["steps"][()]
        momentum = g["momentum_x"][()] / g.attrs["steady_momentum"]
        volume = g["volume"][()] / g["volume"][0] - 1.0
        l2 = g["L2"][()]
        resident = g["resident_kB"][()] / 1024.0
    with rbc_results.read_hdf5(os.path.join(results, "box.h5")) as f:
        box_steps = f["box/steps"][()]
        box_drift = f["box/momentum_drift"][()]
    figure, axes = plt.subplots(1, 4, figsize=(18, 4))
    axes[0].plot(steps, momentum, "-", lw=1)
    axes[0].set_ylabel("P_x / P_x of the steady series")
    axes[0].set_title("momentum against the steady series", fontsize=9)
    axes[1].plot(steps, np.abs(volume) + 1e-17, label="|volume drift|")
    axes[1].plot(box_steps, box_drift + 1e-17, label="periodic box |P - P(0)| / sum m|v|")
    axes[1].set_yscale("log")
    axes[1].legend(fontsize=7)
    axes[1].set_title("drifts against t = 0 (1e-17 added for the log scale)", fontsize=9)
    axes[2].semilogy(steps[1:], l2[1:], "-")
    axes[2].set_ylabel("L2 / U_ref")
    axes[2].set_title("error against the start-up series", fontsize=9)
    axes[3].plot(steps, resident, "-")
    axes[3].set_ylabel("resident memory [MiB]")
    axes[3].set_title("memory of the process", fontsize=9)
    for axis in axes:
        axis.set_xlabel("step")
        axis.grid(True, alpha=0.3)
    figure.tight_layout()
    save(figure, os.path.join(results, "plots"), "long_run")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
