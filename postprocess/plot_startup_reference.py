#!/usr/bin/python3
"""Plot of the study `startup-reference`: the SUNDIALS-integrated start-up flows.

    postprocess/plot_startup_reference.py RESULTS_DIR

reads RESULTS_DIR/results.h5 and writes RESULTS_DIR/plots/profiles.{png,pdf}: for each case, the
CVODE solution across the gap at each comparison time (lines) against its reference (dots: the
series, the exact long-time solution, or a twice-finer integration; deal.II cases: the series),
each panel titled with that reference.
"""
import os
import sys

from plotting import plt, result_groups, save
import rbc_results


def main(results):
    with rbc_results.load(results) as h5:
        y = h5["y"][:] * 1e3
        cases = [name for name in result_groups(h5) if name != "y"]
        columns = 4
        rows = (len(cases) + columns - 1) // columns
        figure, axes = plt.subplots(rows, columns, figsize=(4 * columns, 3.4 * rows), squeeze=False)
        for axis in axes.flat[len(cases):]:
            axis.set_visible(False)
        for axis, case in zip(axes.flat, cases):
            group = h5[case]
            reference = ""
            for key in sorted(group.keys(), key=lambda k: int(k[1:])):
                t = group[key]
                reference = t.attrs.get("reference", b"")
                reference = reference.decode() if isinstance(reference, bytes) else str(reference)
                ys = t["y"][:] * 1e3 if "y" in t else y
                line, = axis.plot(t["u"][:], ys, "-", lw=1, label=f"t = {t.attrs['time_s']:g} s")
                axis.plot(t["u_reference"][:], ys, ".", ms=2, color=line.get_color())
            axis.set_title(f"{case}: lines computed, dots {reference}", fontsize=7)
            axis.set_xlabel("u [m/s]")
            axis.set_ylabel("y [mm]")
            axis.grid(alpha=0.3)
            axis.legend(fontsize=5)
        figure.tight_layout()
        save(figure, os.path.join(results, "plots"), "profiles")
    print(f"plots in {os.path.join(results, 'plots')}: profiles.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
