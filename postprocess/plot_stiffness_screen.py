#!/usr/bin/python3
"""Plots of the study `stiffness-screen`: where a contraction tells a stiffened red cell.

    postprocess/plot_stiffness_screen.py RESULTS_DIR

reads RESULTS_DIR/summary.json and writes to RESULTS_DIR/plots/
- stiffness_sensitivity.{png,pdf}: d ln(transit) / d ln(E_s) between the two sensitivity factors
  against the throat width, one line per parameter set, at the finest spacing with the spread
  between the spacings as error bars; a blocked cell at either factor leaves its width out, marked
  at the bottom;
- stiffness_transit.{png,pdf}: at each parameter set, the transit time over that of the first
  stiffness factor against the factor, one line per throat width (open markers: blocked), and at
  the reference throat the thesis's membrane models beside the project's (the axes of the thesis's
  figs. 4-19 and 4-20: time ratio against spring-constant ratio);
- stiffness_entry.{png,pdf}: the entry delay and the membrane's largest strain in the throat
  against the factor, one line per width (project's model, largest spacing).
"""
import math
import sys

from plotting import plt, save
import rbc_results


def finite(value):
    return value is not None and math.isfinite(value)


def main(results):
    summary = rbc_results.load(results).summary
    runs = summary["runs"]
    sets = sorted({r["parameter_set"] for r in runs}, key=lambda s: s != "thesis")
    largest = max(r["spacing_m"] for r in runs)
    reference_width = summary["throat"]["reference_width_m"]

    figure, axis = plt.subplots(figsize=(6, 4))
    for set_name in sets:
        rows = sorted((s for s in summary["sensitivity"] if s["parameter_set"] == set_name),
                      key=lambda s: s["throat_width_m"])
        shown = [s for s in rows if finite(s["slope"])]
        widths = [s["throat_width_m"] * 1e6 for s in shown]
        slopes = [s["slope"] for s in shown]
        errors = [s["slope_uncertainty"] if finite(s["slope_uncertainty"]) else 0.0 for s in shown]
        axis.errorbar(widths, slopes, yerr=errors, marker="o", capsize=3, label=set_name)
        for s in rows:
            if not finite(s["slope"]):
                axis.plot(s["throat_width_m"] * 1e6, 0.0, "x", color="black")
    low, high = summary["sensitivity_factors"]
    axis.axhline(math.log1p(summary["screen_contrast"]) / math.log(high / low), color="gray", ls="--",
                 label=f"contrast {summary['screen_contrast']:g} between factors {low:g} and {high:g}")
    axis.set_xlabel("throat width W [um]")
    axis.set_ylabel("d ln(transit) / d ln(E_s)")
    axis.set_title("sensitivity of the transit to the membrane's stiffness (x: blocked)")
    axis.legend(fontsize=8)
    save(figure, f"{results}/plots", "stiffness_sensitivity")

    models = sorted({r["model"] for r in runs})
    figure, axes = plt.subplots(1, len(sets), figsize=(5.5 * len(sets), 4), squeeze=False)
    for axis, set_name in zip(axes.flat, sets):
        for width in sorted({r["throat_width_m"] for r in runs if r["parameter_set"] == set_name}):
            for model in models:
                chosen = sorted((r for r in runs if r["parameter_set"] == set_name and r["model"] == model
                                 and r["throat_width_m"] == width and r["spacing_m"] == largest),
                                key=lambda r: r["stiffness_factor"])
                if not chosen:
                    continue
                label = f"W {width * 1e6:g} um" + ("" if model == "project" else f", {model}")
                factors = [r["stiffness_factor"] for r in chosen]
                ratios = [r["transit_ratio_to_first_factor"] if finite(r["transit_ratio_to_first_factor"])
                          else float("nan") for r in chosen]
                line, = axis.plot(factors, ratios, marker="o", ls="-" if model == "project" else ":", label=label)
                for r in chosen:
                    if r["outcome"] == "blocked":
                        axis.plot(r["stiffness_factor"], 1.0, "o", mfc="none", color=line.get_color())
        axis.set_xscale("log")
        # The thesis's figs. 4-19 and 4-20 draw the time ratio from 0 to 2.5: at least that range,
        # so that a change is seen at the thesis's scale.
        low, high = axis.get_ylim()
        axis.set_ylim(min(low, 0.0), max(high, 2.5))
        axis.set_xlabel("stiffness factor (E_s over the set's)")
        axis.set_ylabel("transit time / at the first factor (thesis figs. 4-19, 4-20: 0 to 2.5)")
        axis.set_title(f"{set_name} set (reference throat {reference_width * 1e6:g} um)")
        axis.legend(fontsize=7)
    save(figure, f"{results}/plots", "stiffness_transit")

    figure, axes = plt.subplots(1, 2, figsize=(11, 4))
    for set_name in sets:
        for width in sorted({r["throat_width_m"] for r in runs if r["parameter_set"] == set_name}):
            chosen = sorted((r for r in runs if r["parameter_set"] == set_name and r["model"] == "project"
                             and r["throat_width_m"] == width and r["spacing_m"] == largest),
                            key=lambda r: r["stiffness_factor"])
            factors = [r["stiffness_factor"] for r in chosen]
            label = f"{set_name}, W {width * 1e6:g} um"
            axes[0].plot(factors, [r["entry_delay_s"] * 1e3 if finite(r["entry_delay_s"]) else float("nan")
                                   for r in chosen], marker="o", label=label)
            axes[1].plot(factors, [r["max_strain_in_throat"] if finite(r["max_strain_in_throat"]) else float("nan")
                                   for r in chosen], marker="o", label=label)
    for axis, what in zip(axes, ("entry delay [ms] (front to rear past the entry)", "largest edge strain in the throat")):
        axis.set_xscale("log")
        axis.set_xlabel("stiffness factor")
        axis.set_ylabel(what)
    axes[1].set_yscale("log")
    axes[0].legend(fontsize=7)
    save(figure, f"{results}/plots", "stiffness_entry")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_stiffness_screen.py RESULTS_DIR")
    main(sys.argv[1])
