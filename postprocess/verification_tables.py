#!/usr/bin/python3
"""The tables of docs/verification/, generated from the studies' summary.json.

    /usr/bin/python3 postprocess/verification_tables.py RESULTS [DOCS]

RESULTS holds one folder per study, as `rbc-study run STUDY --output RESULTS/STUDY` writes it
(`scripts/verification_runs.sh RESULTS` runs them all). In every page of DOCS (default
docs/verification) each region

    <!-- table STUDY/NAME -->
    ...
    <!-- end table -->

is rewritten with the table NAME made from RESULTS/STUDY/summary.json and one line saying the
command, the code's version and the machine it came from, so that rerunning the studies and this
script regenerates the pages; README.md's region `overview/studies` (without DOCS) gets every
study's verdict, quick (RESULTS/verify) and full, with the code of each full run; a study RESULTS
has no run of keeps its row. A region whose study has no results is left as it is and named on
stderr; the exit status is 1 if one was, 0 otherwise.
"""
import glob
import json
import os
import re
import sys

REGION = re.compile(r"(<!-- table ([\w.-]+)/([\w.-]+) -->\n)(.*?)(<!-- end table -->)", re.S)


def sci(value, digits=2):
    return "-" if value is None else f"{value:.{digits}e}"


def fixed(value, digits=2):
    return "-" if value is None else f"{value:.{digits}f}"


def markdown(headers, rows):
    """A GitHub pipe table; a bar in a cell is written \\| (as the studies' own tables)."""
    def cell(c):
        return str(c).replace("|", "\\|")
    lines = ["| " + " | ".join(cell(h) for h in headers) + " |", "| " + " | ".join("---:" for _ in headers) + " |"]
    lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def wall_time(p):
    """The study's wall time, with the number of invocations when a restart continued it."""
    wall = p.get("wall_time_s")
    if wall is None:
        return "-"
    n = len(p.get("invocation_wall_times_s", []))
    return minutes(wall) + (f" in {n} invocations" if n > 1 else "")


def command(summary):
    """The command that made the summary, with the MPI ranks it ran on."""
    line = summary.get("provenance", {}).get("command", "rbc-study run " + summary.get("study", "?"))
    ranks = summary.get("ranks", 1)
    return line if ranks <= 1 or line.startswith("mpirun") else f"mpirun -np {ranks} {line}"


def provenance(summary):
    p = summary.get("provenance", {})
    time = "" if p.get("wall_time_s") is None else f", {wall_time(p)}"
    return (f"`{command(summary)}`{time} · code {p.get('code_version', '?')}"
            f" · {p.get('machine', '?')}\n")


def minutes(seconds):
    seconds = round(seconds)
    return f"{seconds // 60} min {seconds % 60} s" if seconds >= 60 else f"{seconds} s"


def by_time(errors):
    return {round(e["time"], 12): e for e in errors}


# ---------------------------------------------------------------------------------------------
# One function per table: summary.json -> Markdown.

def startup_convergence(s):
    orders = {(o["resolutions"][1], round(o["time"], 12)): o for o in s["observed_orders"]}
    rows = []
    for run in s["runs"]:
        for e in run["errors"]:
            o = orders.get((run["resolution"], round(e["time"], 12)))
            rows.append([run["resolution"], fixed(e["time"], 4), sci(e["L2"], 3), fixed(o["L2"]) if o else "-",
                         sci(e["Linf"], 3), fixed(o["Linf"]) if o else "-"])
    return markdown(["n across", "t [s]", "L2/U_ref", "L2 order", "Linf/U_ref", "Linf order"], rows)


def startup_cost(s):
    rows = [[r["resolution"], r["particles"], r["steps"], fixed(r["wall_time_s"]), sci(r["particle_steps_per_s"])]
            for r in s["runs"]]
    return markdown(["n across", "particles", "steps", "wall time [s]", "particle-steps/s"], rows)


def startup_comparison(s):
    times = sorted({round(e["time"], 12) for r in s["runs"] for e in r["errors"]})
    rows = []
    for run in s["runs"]:
        errors = by_time(run["errors"])
        orders = [o["L2"] for o in s["observed_orders"]
                  if o["case"] == run["case"] and o["resolutions"][1] == run["resolution"]]
        order = f"{min(orders):.2f} ... {max(orders):.2f}" if orders else ""
        rows.append([run["case"], run["resolution"]] + [sci(errors[t]["L2"]) if t in errors else "-" for t in times]
                    + [order])
    return markdown(["case", "n"] + [f"L2 at t = {t:g} s" for t in times] + ["L2 order (over the times)"], rows)


def startup_reference(s):
    rows = []
    for c in s["cases"]:
        worst = max(r["max_difference_over_U_ref"] for r in c["comparisons"])
        against = sorted({r["reference"] for r in c["comparisons"]})
        rows.append([c["case"], ", ".join(against), sci(worst, 1), c["cvode_steps"], fixed(c["wall_seconds"])])
    for c in s["finite_element_cases"]:
        worst = max(r["max_difference_over_U_ref"] for r in c["comparisons"])
        rows.append([c["case"] + " (deal.II, BDF2)", "series", sci(worst, 1), c["time_steps"], fixed(c["wall_seconds"])])
    return markdown(["case", "reference", "max abs(u - u_ref) / U_ref over the times", "steps", "wall [s]"], rows)


def fem_straight(s):
    rows = [[lv["refinements"], lv["solver"]["cells"], lv["solver"]["unknowns"], sci(lv["max_velocity_error_over_U_max"], 1),
             sci(lv["rms_velocity_error_over_U_max"], 1), sci(lv["flow_rate_relative_error"], 1)]
            for lv in s["straight"]["levels"]]
    return markdown(["refinements", "cells", "unknowns", "max abs(u - u_ex) / U_max", "rms / U_max", "Q rel. error"], rows)


def fem_contraction(s):
    c = s["contraction"]
    levels = c["levels"]
    rows = []
    for k, lv in enumerate(levels):
        last = k + 1 == len(levels)
        rows.append([lv["refinements"], lv["solver"]["unknowns"], f"{lv['mean_flow_rate_m2_per_s']:.10e}",
                     "(reference)" if last else sci(lv["flow_rate_difference_to_finest_relative"], 1),
                     "(reference)" if last else sci(lv["max_probe_difference_to_finest_over_U_throat"], 1),
                     sci(lv["section_flow_rate_spread_relative"], 1), fixed(lv["solver"]["solve_seconds"])])
    table = markdown(["refinements", "unknowns", "Q [m^2/s]", "abs(Q - Q_fine)/Q_fine", "max probe diff / U_throat",
                      "Q(x) spread", "solve [s]"], rows)
    return table + (f"\nFlow rate: observed order {c['flow_rate_order']:.2f} from the three finest levels, Richardson "
                    f"error of the finest {c['flow_rate_richardson_error_of_finest_relative']:.1e} relative; probes: "
                    f"order {c['probe_order']:.2f}, Richardson error {c['probe_richardson_error_of_finest_over_U_throat']:.1e}"
                    f" U_throat.\n")


def channel_reference(s):
    rows = [["straight" if s.get("channel") == "straight" else s.get("channel"), s["solver"]["unknowns"],
             f"{s['mean_flow_rate_m2_per_s']:.10e}",
             sci(s.get("max_velocity_error_over_U_max"), 1) if "max_velocity_error_over_U_max" in s else "-",
             sci(s["section_flow_rate_spread_relative"], 1), s["solver"]["newton_iterations"], s["solver"]["linear_solver"]]]
    return markdown(["channel", "unknowns", "Q [m^2/s]", "max abs(u - u_ex) / U_max", "Q(x) spread", "Newton steps",
                     "solver"], rows)


def stability_boundary(s):
    rows = []
    for sweep in s["sweeps"]:
        factors = {}
        for p in sweep["points"]:
            factors.setdefault(p["value"], []).append(p)
        for entry in sweep["largest_stable_factor"]:
            points = factors[entry["value"]]
            stops = sorted({p["check"] for p in points if not p["stable"]})
            rows.append([sweep["flow"], sweep["axis"], f"{entry['value']:g}", points[0]["binding_bound"],
                         f"{entry['factor']:g}" if entry["factor"] > 0 else "none",
                         ", ".join(stops) if stops else "none up to the largest factor"])
    return markdown(["flow", "swept", "value", "binding bound", "largest stable factor", "what stops it beyond"], rows)


def long_run(s):
    rows = [["steps", s["steps"]],
            ["fluid volume drift", sci(s["volume_drift"], 1)],
            ["max abs(P_y) / P_x", sci(s["cross_momentum_over_momentum"], 1)],
            ["periodic box: max abs(P - P(0)) / sum m abs(v)", sci(s["box"]["momentum_drift"], 1)],
            ["P_x against the series' steady momentum", sci(s["momentum_against_steady_series"], 2)],
            ["P_x over the second half, max abs(P_x / P_x(middle) - 1)", sci(s["momentum_drift_second_half"], 1)],
            ["L2 / U_ref at the end", sci(s["L2_end"], 2)],
            ["resident memory growth after the first sample [kB]", fixed(s["resident_growth_kB"], 0)]]
    return markdown(["quantity", "value"], rows)


def contraction_flow_rates(s):
    xs = s["reference"]["profile_x_m"]
    rows = []
    for r in s["runs"]:
        rows.append([r["throat_particles"], fixed(r["spacing_m"] * 1e6, 3), f"{100 * r['flow_rate_difference']:+.2f}%"]
                    + [f"{100 * p['flow_rate_difference']:+.2f}%" for p in r["profiles"]] + [sci(r["steady_change"], 1)])
    return markdown(["across the throat", "dx [um]", "Q_SPH vs Q_FE"] + [f"Q({x * 1e6:g} um)" for x in xs]
                    + ["steady change"], rows)


def contraction_flow_errors(s):
    xs = s["reference"]["profile_x_m"]
    orders = {o["throat_particles"][1]: o for o in s["observed_orders"]}
    rows = []
    for r in s["runs"]:
        o = orders.get(r["throat_particles"])
        row = [fixed(r["spacing_m"] * 1e6, 2), sci(r["field_errors"]["L2"]), fixed(o["field_L2"]) if o else "-",
               sci(r["field_errors"]["Linf"]), fixed(o["field_Linf"]) if o else "-"]
        for k, p in enumerate(r["profiles"]):
            row += [sci(p["L2"]), fixed(o["profile_L2"][k]) if o else "-"]
        rows.append(row)
    headers = ["dx [um]", "field L2", "order", "field Linf", "order"]
    for x in xs:
        headers += [f"profile L2 x = {x * 1e6:g} um", "order"]
    return markdown(headers, rows)


def work_precision_fastest(s):
    rows = []
    for flow, data in s["flows"].items():
        for level in data.get("fastest_for_error_level", []):
            rows.append([flow, f"{level['L2_at_most']:g}", level["scheme"], level["resolution"],
                         sci(level["wall_time_s"]), sci(level["L2"])])
    return markdown(["flow", "L2 at most", "fastest scheme", "n across", "wall time [s]", "its L2"], rows)


def work_precision_runs(s):
    rows = []
    for flow, data in s["flows"].items():
        for r in data["runs"]:
            rows.append([flow, r["scheme"], r["resolution"], sci(r["wall_time_s"]),
                         sci(r["errors"]["L2"]) if r["stable"] else "unstable", "*" if r["pareto"] else ""])
    return markdown(["flow", "scheme", "n across", "wall time [s]", "L2/U_ref", "Pareto"], rows)


def verify_studies(s):
    rows = [[x["study"], x["status"], fixed(x["wall_time_s"], 1)] for x in s["studies"]]
    return markdown(["study", "verdict (quick variant)", "wall time [s]"], rows)


def checks(s):
    rows = [[c["name"], c["where"], "-" if c["value"] is None else f"{c['value']:.4g}", c["bound"],
             "PASS" if c["passed"] else "FAIL"] for c in s.get("checks", [])]
    return markdown(["check", "where", "value", "bound", "verdict"], rows)


def parachute_shapes(s):
    rows = []
    for run in s["runs"]:
        for d in run["snapshots"]:
            rows.append([run["parameter_set"], fixed(d["time_s"], 3), fixed(d["centroid_x_m"] * 1e6, 2),
                         fixed(d["u_cell_m_per_s"] * 1e3, 4), fixed(d["velocity_ratio"], 3), fixed(d["di_extents"], 3),
                         fixed(d["di_axes"], 3), fixed(d.get("rear_dimple_m", 0) * 1e6, 3),
                         fixed(d.get("front_dimple_m", 0) * 1e6, 3), "yes" if d["parachute"] else "no"])
    table = markdown(["set", "t [s]", "x_c [um]", "U_cell [mm/s]", "U_cell/U_mean", "DI (extents)", "DI (axes)",
                      "rear dimple [um]", "front dimple [um]", "parachute"], rows)
    return table + "\n" + cell_outcomes(s)


def cell_outcomes(s):
    rows = [[r["tag"], sci(r["max_abs_area_drift"], 1), sci(r["max_abs_perimeter_drift"], 1), r["max_leaked_particles"],
             sci(r["steady_change"], 1), "yes" if r["parachute"] else "no", r["particles"], r["steps"],
             minutes(r["wall_time_s"])] for r in s["runs"]]
    return markdown(["run", "max abs(area drift)", "max abs(perimeter drift)", "leaked", "steady change", "parachute",
                     "particles", "steps", "wall time"], rows)


def parachute_sweep(s):
    rows = []
    for r in s["runs"]:
        end = r["final"]
        rows.append([r["parameter_set"], f"{r['value']:g}", fixed(end["u_cell_m_per_s"] * 1e3, 4),
                     fixed(r["velocity_ratio_to_reference"], 3), fixed(end["u_mean_m_per_s"] * 1e3, 4),
                     fixed(end["velocity_ratio"], 3), fixed(end["di_extents"], 3), "yes" if r["parachute"] else "no",
                     sci(r["steady_change"], 1), sci(r["max_abs_area_drift"], 1), sci(r["max_abs_perimeter_drift"], 1),
                     r["max_leaked_particles"]])
    return markdown(["set", s["swept_parameter"], "U_cell [mm/s]", "/ reference", "U_mean [mm/s]", "U_cell/U_mean",
                     "DI (extents)", "parachute", "steady change", "max abs(area drift)", "max abs(perimeter drift)",
                     "leaked"], rows)


def contraction_transit(s):
    def ms(v):
        return "-" if v is None else fixed(v * 1e3, 3)

    def um(v):
        return "-" if v is None else fixed(v * 1e6, 2)

    rows = [[r["parameter_set"], r["variant"], f"{r['membrane_modulus_N_per_m']:g}", um(r["centroid_x_at_0.001_s"]),
             um(r["centroid_x_at_0.002_s"]), ms(r["entry_time_s"]), ms(r["exit_time_s"]), ms(r["transit_time_s"]),
             "-" if r["transit_ratio_to_reference"] is None else fixed(r["transit_ratio_to_reference"], 3),
             sci(r["max_abs_area_drift"], 1), sci(r["max_abs_perimeter_drift"], 1), r["max_leaked_particles"], r["steps"]]
            for r in s["runs"]]
    return markdown(["set", "variant", "E_s [N/m]", "x_c(1 ms) [um]", "x_c(2 ms) [um]", "entry [ms]", "exit [ms]",
                     "transit [ms]", "/ at the reference modulus", "max abs(area drift)", "max abs(perimeter drift)",
                     "leaked", "steps"], rows)


def stiffness_screen_points(s):
    def ms(v):
        return "-" if v is None else fixed(v * 1e3, 3)

    rows = [[r["parameter_set"], r["model"], fixed(r["throat_width_m"] * 1e6, 2), f"{r['stiffness_factor']:g}",
             f"{r['membrane_modulus_N_per_m']:g}", fixed(r["spacing_m"] * 1e6, 3), r["outcome"], ms(r["entry_delay_s"]),
             ms(r["transit_time_s"]),
             "-" if r["transit_ratio_to_first_factor"] is None else fixed(r["transit_ratio_to_first_factor"], 3),
             sci(r["max_strain_in_throat"], 1), sci(r["max_abs_perimeter_drift"], 1),
             "yes" if r["stretched_past_lysis"] else "no", sci(r["max_abs_area_drift"], 1),
             r["max_leaked_particles"], minutes(r["wall_time_s"])]
            for r in s["runs"]]
    return markdown(["set", "model", "W [um]", "factor", "E_s [N/m]", "dx [um]", "outcome", "entry delay [ms]",
                     "transit [ms]", "/ first factor", "max strain in throat", "max abs(perimeter drift)",
                     "past lysis", "max abs(area drift)", "leaked", "wall time"], rows)


def stiffness_screen_sensitivity(s):
    low, high = s["sensitivity_factors"]
    rows = []
    for x in s["sensitivity"]:
        per = ", ".join(f"{fixed(p['spacing_m'] * 1e6, 3)} um: {fixed(p['slope'], 3)}" for p in x["per_spacing"])
        rows.append([x["parameter_set"], fixed(x["throat_width_m"] * 1e6, 2), fixed(x["slope"], 3),
                     fixed(x["slope_uncertainty"], 3), fixed(x["contrast"], 3), fixed(x["contrast_uncertainty"], 3),
                     "yes" if x["passes_every_factor"] else "no", "yes" if x["stretched_past_lysis"] else "no", per])
    shows = []
    for set_name, f in s["stiffness_shows"].items():
        w = f["widest_width_with_contrast_m"]
        shows.append(f"{set_name}: " + ("none of the widths screened" if w is None else
                                        f"{fixed(w * 1e6, 2)} um (contrast {fixed(f['contrast'], 3)} "
                                        f"+- {fixed(f['contrast_uncertainty'], 3)})"))
    return (markdown(["set", "W [um]", f"d ln t / d ln E_s ({low:g} to {high:g})", "+-", "contrast", "+-",
                      "passes every factor", "past lysis", "per spacing"], rows)
            + f"\nThe widest throat with a contrast of at least {s['screen_contrast']:g} at every spacing, no cell "
            f"stretched past lysis: "
            + "; ".join(shows) + ".\n")


def suspension_laws(s):
    rows = []
    for r in s["runs"]:
        st, v = r["steady"], r["in_vitro"]
        rows.append([r["parameter_set"], fixed(r["width_m"] * 1e6, 1), r["cells"], fixed(r["hematocrit"], 3),
                     fixed(st["discharge_hematocrit"]["mean"], 3), fixed(st["relative_viscosity"]["mean"], 3),
                     fixed(st["relative_viscosity"]["spread"], 3), fixed(v["relative_viscosity_pries_1992"], 3),
                     fixed(v["relative_viscosity_ratio"], 3), fixed(st["tube_over_discharge"]["mean"], 3),
                     fixed(v["tube_over_discharge_pries_1990"], 3), fixed(v["tube_over_discharge_ratio"], 3),
                     fixed(st["cell_free_layer"]["mean"] * 1e6, 2), minutes(r["wall_time_s"])])
    return markdown(["set", "W [um]", "cells", "H_T placed", "H_D", "mu_rel", "spread", "in vitro (Pries 1992)",
                     "ratio", "H_T/H_D", "in vitro (Pries 1990)", "ratio", "cell-free layer [um]", "wall time"], rows)


def suspension_steady(s):
    rows = []
    for r in s["runs"]:
        for name, a in r["steady"].items():
            rows.append([r["parameter_set"], name, sci(a["mean"], 4), fixed(a["spread"], 4), fixed(a["change"], 4),
                         ", ".join(sci(m, 4) for m in a["window_means"])])
    return markdown(["set", "quantity (SI units)", "mean", "spread", "change", "window means"], rows)


def capsule_ladder(s):
    rows = [[r["set"], r["cells_across"], r["markers"], r["unknowns"], r["steps"], fixed(r["u_cell_m_per_s"] * 1e3, 4),
             fixed(r["velocity_ratio"], 3), fixed(r["di_extents"], 3), fixed(r["rear_dimple_m"] * 1e6, 3),
             fixed(r["front_dimple_m"] * 1e6, 3), "yes" if r["parachute"] else "no", sci(r["steady_change"], 1),
             sci(r["max_area_drift"], 1), fixed(r["to_finest"]["hausdorff_m"] * 1e6, 3), minutes(r["wall_time_s"])]
            for r in s["runs"]]
    return markdown(["set", "cells across", "markers", "unknowns", "steps", "U_cell [mm/s]", "U_cell/U_mean",
                     "DI (extents)", "rear dimple [um]", "front dimple [um]", "parachute", "steady change",
                     "max area drift", "Hausdorff to finest [um]", "wall time"], rows)


def cell_shape_comparison(s):
    rows = []
    for cell_set in s["sets"]:
        capsule = cell_set["capsule"]
        for r in cell_set["runs"]:
            c = r["to_capsule"]
            rows.append([cell_set["set"], fixed(r["spacing_m"] * 1e6, 3), fixed(c["hausdorff_m"] * 1e6, 3),
                         fixed(r["hausdorff_to_capsule_in_spacings"], 2), fixed(c["mean_m"] * 1e6, 3),
                         fixed(c["centroid_x_difference_m"] * 1e6, 2), f"{100 * c['u_cell_relative_difference']:+.1f}%",
                         fixed(r["final"]["velocity_ratio"], 3), fixed(capsule["velocity_ratio"], 3),
                         fixed(r["to_finest"]["hausdorff_m"] * 1e6, 3)])
    return markdown(["set", "spacing [um]", "Hausdorff to capsule [um]", "in spacings", "mean distance [um]",
                     "x_c - x_c(capsule) [um]", "U_cell vs capsule", "U_cell/U_mean", "capsule's",
                     "Hausdorff to finest SPH [um]"], rows)


def bench_throughput(s):
    rows = []
    for m in s["measurements"]:
        how = (f"{m['independent_copies']} independent copies" if m["independent_copies"] else
               f"{m['threads']} thread" + ("s" if m["threads"] > 1 else "") +
               (f", {m['thread_split']} split" if m["thread_split"] not in ("none", "measured") else ""))
        rows.append([m["scene"], m["particles"], how, fixed(m["ns_per_particle_step"], 1),
                     fixed(m["speedup_over_fewest_threads"], 2), sci(m["median_pair_interactions_per_s"])])
    table = markdown(["scene", "particles", "threads", "ns per particle-step", "speedup", "pair interactions/s"], rows)
    flat = "; ".join(f"{f['scene']} on {f['threads']} thread{'s' if f['threads'] > 1 else ''}: {f['max_over_min']:.2f}"
                     for f in s.get("size_flatness", []))
    return table + (f"\nThe time per particle-step over the sizes, largest over smallest: {flat}.\n" if flat else "")


def bench_baseline(s):
    """This build against the baseline build, measured alternately in the one run."""
    rows = [[c["scene"], c["particles"], f"{c['threads']} thread" + ("s" if c["threads"] > 1 else ""),
             fixed(1e9 / c["median_this_build"], 1), fixed(1e9 / c["median_baseline"], 1), fixed(c["speedup"], 2)]
            for c in s.get("baseline_comparison", [])]
    b = s.get("baseline", {})
    return (markdown(["scene", "particles", "threads", "this build [ns per particle-step]",
                      "baseline [ns per particle-step]", "speedup"], rows) +
            f"\nThis build: code {b.get('this_code_version', '?')}; the baseline: code {b.get('code_version', '?')}.\n")


TABLES = {
    "convergence": startup_convergence, "cost": startup_cost, "errors": startup_comparison,
    "cases": startup_reference, "straight": fem_straight, "contraction": fem_contraction,
    "solve": channel_reference, "boundary": stability_boundary, "drifts": long_run,
    "flow_rates": contraction_flow_rates, "field_errors": contraction_flow_errors,
    "fastest": work_precision_fastest, "runs": work_precision_runs, "studies": verify_studies, "checks": checks,
    "shapes": parachute_shapes, "sweep": parachute_sweep, "transit": contraction_transit, "capsule": capsule_ladder,
    "comparison": cell_shape_comparison, "throughput": bench_throughput, "baseline": bench_baseline, "points": stiffness_screen_points,
    "sensitivity": stiffness_screen_sensitivity, "laws": suspension_laws, "steady": suspension_steady,
}


def cells_of(line):
    """The cells of a Markdown table row, a bar escaped as \\| kept inside its cell."""
    return [x.strip() for x in re.split(r"(?<!\\)\|", line.strip())[1:-1]]


def overview(results, previous):
    """Every study's verdict: its quick variant's (RESULTS/verify) and its full run's (RESULTS/STUDY), with
    the code each full run came from. A study RESULTS holds no full run of keeps its row of `previous`
    (the region as it was), and without RESULTS/verify the quick column and line are kept, so that
    rerunning some studies updates their rows only."""
    kept, kept_quick = {}, None
    for line in previous.splitlines():
        if line.startswith("| ") and not line.startswith("| ---"):
            cells = cells_of(line)
            if len(cells) == 6 and cells[0] != "study":
                kept[cells[0]] = cells
        elif line.startswith("quick variants:"):
            kept_quick = line.split(" · ")[0]
    quick = {}
    path = os.path.join(results, "verify", "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            verify = json.load(f)
        quick = {x["study"]: x for x in verify["studies"]}
    rows, machines, old_machines = [], set(), previous_machines(previous)
    studies = set(quick) | set(kept) | {d for d in os.listdir(results) if os.path.exists(
        os.path.join(results, d, "summary.json")) and d != "verify"}
    for study in sorted(studies, key=study_order):
        q, old = quick.get(study), kept.get(study)
        full = os.path.join(results, study, "summary.json")
        if q:
            cells = [study, f"{q['status']}, {q['wall_time_s']:.0f} s"]
        else:
            cells = [study, old[1] if old and not quick else "-"]
        if os.path.exists(full):
            with open(full) as f:
                s = json.load(f)
            checks = s.get("checks", [])
            failed = sum(not c["passed"] for c in checks)
            n = f"{len(checks)} check" + ("" if len(checks) == 1 else "s")
            verdict = "no checks" if not checks else f"PASS ({n})" if failed == 0 else f"FAIL ({failed} of {n})"
            p = s.get("provenance", {})
            cells += [verdict, wall_time(p), p.get("code_version", "?"),
                      f"`{command(s)}`"]
            machines.add(p.get("machine", "?"))
        elif old:
            cells += old[2:]
            machines |= old_machines
        else:
            cells += ["not in this record", "-", "-", "-"]
        rows.append([c.replace("\\|", "|") for c in cells])
    table = markdown(["study", "quick (verify)", "full run", "full wall time", "code", "command"], rows)
    if quick:
        machines.add(verify.get("provenance", {}).get("machine", "?"))
        head = f"quick variants: `rbc-study run verify`, code {verify.get('provenance', {}).get('code_version', '?')} · "
    else:
        head = kept_quick + " · " if kept_quick else ""
    return table + f"\n{head}{'; '.join(sorted(machines or old_machines)) or '?'}\n"


def previous_machines(previous):
    """The machines named by the last line of the region as it was (after its last ' · ', '; '-separated)."""
    for line in previous.splitlines():
        if line.startswith("quick variants:") or line.startswith("full runs:"):
            return set(line.split(" · ")[-1].split("; "))
    return set()


def study_order(name):
    order = ["poiseuille-convergence", "couette-convergence", "startup-reference", "startup-comparison",
             "fem-convergence", "channel-reference", "contraction-reference", "parachute", "parachute-stiffness",
             "parachute-density-ratio", "parachute-viscosity-ratio", "contraction", "stiffness-screen",
             "suspension", "apparent-viscosity", "contraction-flow", "capsule-reference", "cell-shape", "work-precision", "stability-map", "long-run", "bench"]
    return order.index(name) if name in order else len(order)


def main(results, docs, pages):
    missing = []

    def rewrite(match):
        head, study, table, _, end = match.groups()
        if study == "overview":
            return head + "\n" + overview(results, match.group(4)) + end
        path = os.path.join(results, study, "summary.json")
        if not os.path.exists(path) or table not in TABLES:
            missing.append(f"{study}/{table}")
            return match.group(0)
        with open(path) as f:
            summary = json.load(f)
        return head + "\n" + TABLES[table](summary) + "\n" + provenance(summary) + end

    for page in sorted(glob.glob(os.path.join(docs, "*.md"))) + pages:
        with open(page) as f:
            text = f.read()
        new = REGION.sub(rewrite, text)
        if new != text:
            with open(page + ".part", "w") as f:
                f.write(new)
            os.replace(page + ".part", page)
    for name in missing:
        print(f"verification_tables: no results for {name} in {results}; left as it was", file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    here = os.path.dirname(os.path.abspath(__file__))
    docs_dir = sys.argv[2] if len(sys.argv) == 3 else os.path.join(here, "..", "docs", "verification")
    # README's overview of the studies, when the pages are the repository's own.
    readme = [os.path.join(here, "..", "README.md")] if len(sys.argv) == 2 else []
    sys.exit(main(sys.argv[1], docs_dir, readme))
