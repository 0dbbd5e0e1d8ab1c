#!/usr/bin/python3
"""Plots of the study `apparent-viscosity`: red-cell suspensions over channel width and hematocrit.

    postprocess/plot_apparent_viscosity.py RESULTS_DIR

reads RESULTS_DIR/summary.json and writes to RESULTS_DIR/plots/
- viscosity_against_width.{png,pdf}: the relative apparent viscosity against the channel width,
  one line per hematocrit with the windows' spread as error bars, and the in-vitro law of a tube
  of that diameter at the same hematocrit (Pries et al. 1992) dashed in the same colour;
- viscosity_against_hematocrit.{png,pdf}: the same against the discharge hematocrit, one line per
  width;
- fahraeus_and_layer.{png,pdf}: H_T / H_D against the width with the law of Pries et al. 1990,
  and the cell-free layer against the width.
"""
import sys

from plotting import plt, save
import rbc_results


def main(results):
    summary = rbc_results.load(results).summary
    runs = summary["runs"]
    hematocrits = sorted({r["target_hematocrit"] for r in runs})
    widths = sorted({r["width_m"] for r in runs})
    curves = {c["hematocrit"]: c for c in summary["in_vitro_curves"]}

    def at(h):
        return sorted((r for r in runs if r["target_hematocrit"] == h), key=lambda r: r["width_m"])

    figure, axis = plt.subplots(figsize=(6, 4))
    for k, h in enumerate(hematocrits):
        rows = at(h)
        mu = [r["steady"]["relative_viscosity"] for r in rows]
        axis.errorbar([r["width_m"] * 1e6 for r in rows], [m["mean"] for m in mu],
                      yerr=[m["mean"] * m["spread"] for m in mu], marker="o", capsize=3, color=f"C{k}",
                      label=f"2D channel, H = {h:g}")
        c = curves[h]
        axis.plot(c["diameter_um"], c["relative_viscosity_pries_1992"], ls="--", color=f"C{k}",
                  label=f"tube in vitro (Pries 1992), H_D = {h:g}")
    axis.set_xscale("log")
    axis.set_xlabel("channel width W, tube diameter D [um]")
    axis.set_ylabel("relative apparent viscosity")
    axis.set_title("the Fåhræus-Lindqvist effect: 2D channels beside tubes")
    axis.legend(fontsize=7)
    save(figure, f"{results}/plots", "viscosity_against_width")

    figure, axis = plt.subplots(figsize=(6, 4))
    for k, w in enumerate(widths):
        rows = sorted((r for r in runs if r["width_m"] == w), key=lambda r: r["target_hematocrit"])
        axis.errorbar([r["steady"]["discharge_hematocrit"]["mean"] for r in rows],
                      [r["steady"]["relative_viscosity"]["mean"] for r in rows],
                      yerr=[r["steady"]["relative_viscosity"]["mean"] * r["steady"]["relative_viscosity"]["spread"]
                            for r in rows], marker="o", capsize=3, color=f"C{k}", label=f"W = {w * 1e6:g} um")
    axis.set_xlabel("discharge hematocrit H_D")
    axis.set_ylabel("relative apparent viscosity")
    axis.legend(fontsize=8)
    save(figure, f"{results}/plots", "viscosity_against_hematocrit")

    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    for k, h in enumerate(hematocrits):
        rows = at(h)
        x = [r["width_m"] * 1e6 for r in rows]
        left.plot(x, [r["steady"]["tube_over_discharge"]["mean"] for r in rows], marker="o", color=f"C{k}",
                  label=f"2D channel, H = {h:g}")
        c = curves[h]
        left.plot(c["diameter_um"], c["tube_over_discharge_pries_1990"], ls="--", color=f"C{k}",
                  label=f"tube in vitro (Pries 1990), H_D = {h:g}")
        right.plot(x, [r["steady"]["cell_free_layer"]["mean"] * 1e6 for r in rows], marker="o", color=f"C{k}",
                   label=f"H = {h:g}")
    for a in (left, right):
        a.set_xscale("log")
        a.set_xlabel("channel width W [um]")
    left.set_ylabel("H_T / H_D (the Fåhræus effect)")
    right.set_ylabel("cell-free layer [um]")
    left.legend(fontsize=7)
    right.legend(fontsize=8)
    save(figure, f"{results}/plots", "fahraeus_and_layer")


if __name__ == "__main__":
    main(sys.argv[1])
