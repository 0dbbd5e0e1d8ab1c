#!/usr/bin/python3
"""Plots of the studies `channel-reference` and `contraction-reference`.

    postprocess/plot_channel_reference.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and writes RESULTS_DIR/plots/profiles.{png,pdf}: the deal.II velocity
(u, v) and pressure across the channel at each profile station, and the section flow rate Q(x),
which Taylor-Hood conserves to the discretisation error (straight channel: against the exact
parabola's flow rate F W^3 / (12 nu), drawn as a line).
"""
import os
import sys

from plotting import plt, save
import rbc_results


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    plots = os.path.join(results, "plots")
    with data as h5:
        stations = sorted(h5["profiles"].keys(), key=lambda k: int(k[1:]))
        figure, axes = plt.subplots(1, 4, figsize=(15, 4))
        for key in stations:
            g = h5["profiles"][key]
            label = f"x = {g.attrs['x'] * 1e6:g} um"
            y = g["y"][:] * 1e6
            axes[0].plot(g["u"][:] * 1e3, y, label=label)
            axes[1].plot(g["v"][:] * 1e3, y, label=label)
            axes[2].plot(g["p"][:], y, label=label)
        for axis, label in zip(axes[:3], ("u [mm/s]", "v [mm/s]", "p [Pa] (zero mean)")):
            axis.set_xlabel(label)
            axis.set_ylabel("y [um]")
            axis.grid(alpha=0.3)
            axis.legend(fontsize=7)
        sections = h5["sections"]
        axes[3].plot(sections["x"][:] * 1e6, sections["flow_rate"][:], "o-", ms=3, label="Q(x), deal.II")
        p = summary["parameters"]
        if summary.get("channel") == "straight":
            w = float(p["channel_width"])
            exact = float(p["body_force"]) * w ** 3 / (12 * float(p["kinematic_viscosity"]))
            axes[3].axhline(exact, color="k", ls=":", label="exact F W^3 / (12 nu)")
        axes[3].set_xlabel("x [um]")
        axes[3].set_ylabel("Q [m^2/s]")
        axes[3].grid(alpha=0.3)
        axes[3].legend(fontsize=7)
        unknowns = summary["solver"]["unknowns"]
        figure.suptitle(f"{summary['study']}: deal.II Taylor-Hood steady flow ({unknowns} unknowns)", fontsize=9)
        save(figure, plots, "profiles")
    print(f"plots in {plots}: profiles.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
