// Study `stiffness-screen` (docs/physics.md section 3, "Stiffness screen"; thesis section 4.2.2,
// figs. 4-19 and 4-20): whether a contraction tells a stiffened red cell from a healthy one. The
// cell is carried through the contraction of the thesis at several throat widths, its membrane
// stiffened by several factors, in both parameter sets; at each point the transit time, the entry
// delay, the largest strain and bending of the membrane in the throat, and whether it passes or
// is blocked. The sensitivity d ln(transit) / d ln(E_s) between two stiffness factors is taken at
// two spacings at least, its uncertainty their difference. At the thesis's throat the thesis's
// own choices (springs alone; springs alone with its cubic spline at h = 2 dx) are run beside the
// project's model, so that what makes the difference is shown by runs.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/scenes/cell_run.h"
#include "studies/scenes/cell_scene.h"
#include "studies/scenes/channel_parameters.h"
#include "studies/scenes/throat_passage.h"

namespace studies {

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

// The membrane models compared at the reference throat (docs/physics.md section 6).
struct Model {
  std::string name;
  std::vector<std::pair<std::string, std::string>> overrides;  // NAME (of the set, or a numerics parameter), VALUE
};
const Model project_model{"project", {}};
const std::vector<Model>& reference_throat_models() {
  static const std::vector<Model> models{
      {"springs_alone", {{"set.bending_modulus", "0"}, {"set.area_modulus", "0"}, {"set.perimeter_modulus", "0"}}},
      {"thesis_numerics",
       {{"set.bending_modulus", "0"},
        {"set.area_modulus", "0"},
        {"set.perimeter_modulus", "0"},
        {"kernel", "cubic_spline"},
        {"smoothing_ratio", "2"}}}};
  return models;
}

const CheckDefinition sensitivity_grows_check{
    "sensitivity_grows",
    "d ln(transit)/d ln(E_s) at the narrowest throat the cell passes at every stiffness, less that at the reference "
    "throat, less their resolution uncertainty",
    "", BoundKind::at_least, "0", "0", "the sensitivity at the reference throat (the thesis's 5 um)",
    "the thesis's claim behind the screen: a narrower throat makes the transit more sensitive to the membrane's "
    "stiffness; a difference within the two spacings' disagreement is no evidence of it"};

const CheckDefinition decided_check{
    "decided", "runs that reached end_time with the cell neither through the throat nor blocked in it", "",
    BoundKind::at_most, "0", "0", "the screen's two outcomes, passed and blocked",
    "a run that is neither has no answer: end_time was too short for it"};

// passed: the centroid left the throat; blocked: stopped in it (blocked_in_throat); unfinished:
// neither by end_time.
std::string outcome_of(const CellRunResult& run, const ThroatPassage& passage) {
  return passage.passed ? "passed" : run.stopped_early ? "blocked" : "unfinished";
}

// The driving of a point (StiffnessScreenStudy::drive_of).
struct Drive {
  double body_force = 0.0, sound_speed = 0.0;
};

struct Point {
  std::string set, model;
  double width = 0.0, factor = 0.0, spacing = 0.0, modulus = 0.0, bending_modulus = 0.0;
  std::string tag;
  Drive drive;
};

std::string text_of(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

class StiffnessScreenStudy : public Study {
 public:
  std::string name() const override { return "stiffness-screen"; }
  std::string plot_script() const override { return "plot_stiffness_screen.py"; }
  std::string summary() const override {
    return "where a contraction tells a stiffened red cell: transit time, entry delay, strain and bending against "
           "the membrane's stiffness across throat widths, both parameter sets, two spacings, the thesis's "
           "membrane model beside the project's";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::contraction, quick);
    use_implicit_viscosity_by_default(p);
    declare_cell_run_parameters(p, quick ? "0.004" : "0.03", quick ? "0.002" : "0.002", quick ? "2e-5" : "1e-5");
    p.set_default("snapshots", "false");
    // The cell starts in the taper, 7 um before the throat: it reaches the throat's entry in about
    // 1 ms at the screen's driving.
    p.set_default("cell_x", "8e-6");
    // A throat 10 um long (the contraction's is 20 um): the transit, from the centroid's entry to
    // its exit, takes half the time.
    p.set_default("period", "40e-6");
    // The quick variant screens the reference throat alone, with the project's model, at 1 um: the
    // narrower throats would be four particles across or fewer, where the cell's area drifts beyond
    // its bound, and without its area law the cell's 13 cytoplasm particles do not hold its area.
    if (quick) p.set_default("parameter_sets", "thesis");
    // The soft physiological membrane at narrow throats (docs/physics.md section 3, "Stiffness
    // screen"): its particles slide along it, stretching edges at the cell's sides and bunching at
    // its rear.
    p.declare_integer("thesis.membrane_refinement", "1",
                      "membrane particles over those of the rest perimeter at the particle spacing, with "
                      "membrane_particles = 0 [thesis set]",
                      1, 4);
    p.declare_integer("physiological.membrane_refinement", "2",
                      "membrane particles over those of the rest perimeter at the particle spacing, with "
                      "membrane_particles = 0: at 2 a gap between two of them stays within 1.1 spacings up to "
                      "the worm-like chain's full extension 2.2 l0 (at 1, entering a 3 um throat, edges at the "
                      "cell's sides stretch to 1.46 l0 and let plasma through) [physiological set]",
                      1, 4);
    p.set_default("physiological.spring_law", "worm_like_chain_power");
    p.declare_real_list("throat_widths", quick ? "5e-6" : "2e-6,3e-6,4e-6,5e-6", "m",
                        "throat widths of the screen (every spacing must divide each; the reference throat, "
                        "throat_width, among them)",
                        0.0, false);
    p.declare_real_list("stiffness_factors", quick ? "1,10" : "1,3,10,100", "",
                        "multiples of each set's membrane modulus E_s (and of its bending modulus, with "
                        "stiffen_bending) the cell is given, one run each",
                        0.0, false);
    p.declare_flag("stiffen_bending", true,
                   "stiffen the bending modulus by the same factor as E_s (a stiffened cell's membrane and "
                   "cytoskeleton stiffen together); false: E_s alone");
    p.declare_real_list("sensitivity_factors", "1,10", "",
                        "the two stiffness factors the sensitivity d ln(transit) / d ln(E_s) is taken between (the "
                        "thesis's reference and ten times it), run at every spacing",
                        0.0, false);
    p.declare_real_list("spacings", quick ? "1e-6" : "3.333333333333e-7,0.5e-6", "m",
                        "particle spacings, increasing: the largest runs every point, the others the sensitivity factors "
                        "at every width; the sensitivity is the finest's, its resolution uncertainty the spread "
                        "between the spacings",
                        0.0, false);
    p.declare_choice("drive", "same_throat_velocity",
                     "same_throat_velocity: each width driven so that its throat's centreline velocity without the "
                     "cell (lubrication theory) is the set's throat_velocity; same_pressure: every width at the body "
                     "force that drives the reference throat to it; the sound speed, sound_speed for the thesis set "
                     "at the reference throat, grows as the square root of the force (the same density variation "
                     "for every run)",
                     {"same_throat_velocity", "same_pressure"});
    const std::string sound_speed_factor =
        "the set's sound speed over that which keeps the driving's density variation at the thesis set's at the "
        "reference throat";
    p.declare_real("thesis.sound_speed_factor", "1", "", sound_speed_factor + " (sound_speed there) [thesis set]",
                   0.0, false);
    p.declare_real("physiological.sound_speed_factor", "2", "",
                   sound_speed_factor +
                       ": the soft membrane wraps the throat's corners and folds at its rear, and the films it holds "
                       "there carry pressures beyond the driving's (at 1, a plasma particle in such a film is "
                       "compressed past 10% at the 3 and 4 um throats) [physiological set]",
                   0.0, false);
    p.declare_real("thesis.throat_velocity", "1.5e-2", "m/s",
                   "the screen's operating point, the throat's centreline velocity without the cell (the thesis set's "
                   "contraction driving; Ca 4e-3) [thesis set]",
                   0.0, false);
    p.declare_real("physiological.throat_velocity", "3e-3", "m/s",
                   "the screen's operating point, the throat's centreline velocity without the cell (the "
                   "physiological set's contraction driving, Ca 0.7; at 1.5 cm/s, Ca 3.6, plasma passes between its "
                   "membrane particles at 0.5 um) [physiological set]",
                   0.0, false);
    p.declare_text("reference_throat_models", quick ? "none" : "springs_alone,thesis_numerics",
                   "membrane models run at the reference throat beside the project's, thesis set, every stiffness "
                   "factor, largest spacing: springs_alone (no bending, area or perimeter law, as the thesis), "
                   "thesis_numerics (springs alone with the thesis's cubic spline at h = 2 dx); none: the project's alone");
    p.declare_real("blocked_window", "2e-3", "s",
                   "a cell whose front is in the throat and whose centroid moved slower than blocked_speed over "
                   "this time is blocked: its run stops",
                   0.0, false);
    p.declare_real("blocked_speed", "0.02", "",
                   "the centroid's mean speed over blocked_window, over the set's throat_velocity, below which a "
                   "cell in the throat is blocked (relative to the set's velocity: a cell entering slowly, at a "
                   "fraction of it, is not taken for blocked)",
                   0.0, false);
    p.declare_real("lysis_strain", "0.04", "",
                   "the membrane's length strain |L/L0 - 1| past which it ruptures (the lipid bilayer lyses at 3-4% "
                   "areal strain): a cell that passes only by stretching further would lyse, so no screen measures "
                   "it; such points are marked and left out of the stated width",
                   0.0, false);
    p.declare_real("screen_contrast", "0.2", "",
                   "the transit-time contrast a screen needs between the reference and the stiffened cell "
                   "(transit(f2) / transit(f1) - 1 of the sensitivity factors)",
                   0.0, false);
    declare_cell_checks(p, quick, false);
    declare_check(p, decided_check, quick);
    declare_check(p, sensitivity_grows_check, quick);
  }

  void validate(const ParameterSet& p) const override {
    cell_run_options(p, "check");
    for (const Point& point : plan(p)) estimated_work(scene_of(p, point), p.real("end_time"), point.tag);
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<Point> points = plan(p);
    const double entry = p.real("wide_length") + p.real("taper_length");
    const double exit = p.real("period") - entry;
    const double window = p.real("blocked_window");
    std::vector<PlannedCellRun> cell_runs;
    for (const Point& point : points) {
      const double distance = p.real("blocked_speed") * p.real(point.set + ".throat_velocity") * window;
      CellScene scene = scene_of(p, point);
      const double work = estimated_work(scene, p.real("end_time"), point.tag);
      CellRunOptions options = cell_run_options(p, point.tag);
      // Stops once the cell has left the throat, or once it is blocked in it: its front past the
      // entry and its centroid advanced less than `distance` over the last `window`, blocked_speed
      // times the set's throat velocity times the window.
      options.stop_when = [exit, entry, window, distance](const CellDiagnostics& d,
                                                           const std::vector<CellDiagnostics>& history) {
        return d.centroid_x >= exit || blocked_in_throat(d, history, entry, window, distance);
      };
      cell_runs.push_back({std::move(scene), std::move(options), work});
    }
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<CellRunResult> runs = run_cell_scenes(std::move(cell_runs), checkpoints, out, context, name());
    if (context.rank != 0) return {};

    std::vector<ThroatPassage> transits;
    for (const CellRunResult& r : runs) transits.push_back(throat_passage(r.history, entry, exit));
    auto find = [&](const std::string& set, const std::string& model, double width, double factor, double spacing) {
      for (std::size_t k = 0; k < points.size(); ++k)
        if (points[k].set == set && points[k].model == model && same(points[k].width, width) &&
            same(points[k].factor, factor) && same(points[k].spacing, spacing))
          return static_cast<long>(k);
      return -1L;
    };
    const std::vector<double> widths = p.real_list("throat_widths"), factors = p.real_list("stiffness_factors"),
                              spacings = p.real_list("spacings"), pair = p.real_list("sensitivity_factors");
    const double reference_width = p.real("throat_width"), lysis = p.real("lysis_strain");

    // The sensitivity at each set, width and spacing; its uncertainty the spread over the spacings.
    struct Sensitivity {
      std::string set;
      double width = 0.0;
      std::vector<double> slope, contrast;  // per spacing
      double slope_uncertainty = nan, contrast_uncertainty = nan;
      bool passes_all = true;  // the cell passed at every factor (at the largest spacing)
      bool lysed = false;      // stretched past lysis_strain at a sensitivity factor
    };
    std::vector<Sensitivity> sensitivities;
    for (const std::string& set : chosen_parameter_sets(p))
      for (double w : widths) {
        Sensitivity s{set, w, {}, {}, nan, nan, true, false};
        for (double dx : spacings) {
          const long a = find(set, project_model.name, w, pair[0], dx), b = find(set, project_model.name, w, pair[1], dx);
          const double ratio = transits[b].transit / transits[a].transit;
          s.lysed = s.lysed || runs[a].max_perimeter_drift > lysis || runs[b].max_perimeter_drift > lysis;
          s.contrast.push_back(ratio - 1.0);
          s.slope.push_back(std::log(ratio) / std::log(pair[1] / pair[0]));
        }
        for (double f : factors)
          s.passes_all = s.passes_all && transits[find(set, project_model.name, w, f, spacings.back())].passed;
        if (spacings.size() > 1) {
          auto spread = [](const std::vector<double>& v) {
            const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
            return *hi - *lo;
          };
          s.slope_uncertainty = spread(s.slope);
          s.contrast_uncertainty = spread(s.contrast);
        }
        sensitivities.push_back(s);
      }

    Verdict verdict(p, name());
    std::size_t unfinished = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) unfinished += outcome_of(runs[k], transits[k]) == "unfinished";
    verdict.add(decided_check, "every run", double(unfinished));
    for (std::size_t k = 0; k < runs.size(); ++k) {
      // The springs-alone models have no area law: their area drift is reported, a finding about
      // the thesis's model, and not bound by the area law's check.
      check_cell_run(verdict, runs[k], false, points[k].model == project_model.name);
    }
    nlohmann::json finding = nlohmann::json::object();
    for (const std::string& set : chosen_parameter_sets(p)) {
      const Sensitivity* reference = nullptr;
      const Sensitivity* narrowest = nullptr;
      for (const Sensitivity& s : sensitivities) {
        if (s.set != set) continue;
        if (same(s.width, reference_width)) reference = &s;
        if (s.passes_all && std::isfinite(s.slope[0]) && (!narrowest || s.width < narrowest->width)) narrowest = &s;
      }
      if (reference && narrowest && narrowest != reference) {
        const double u = (std::isnan(narrowest->slope_uncertainty) ? 0.0 : narrowest->slope_uncertainty) +
                         (std::isnan(reference->slope_uncertainty) ? 0.0 : reference->slope_uncertainty);
        verdict.add(sensitivity_grows_check,
                    set + ", W " + number(narrowest->width * 1e6) + " um against " + number(reference_width * 1e6) +
                        " um",
                    narrowest->slope[0] - reference->slope[0] - u);
      }
      // The widest throat at which the contrast at every spacing reaches the screen's contrast, no
      // cell stretched past lysis: there stiffness shows.
      const Sensitivity* shows = nullptr;
      for (const Sensitivity& s : sensitivities) {
        if (s.set != set) continue;
        const double low = *std::min_element(s.contrast.begin(), s.contrast.end());
        if (!s.lysed && std::isfinite(low) && low >= p.real("screen_contrast") && (!shows || s.width > shows->width))
          shows = &s;
      }
      finding[set] = {{"widest_width_with_contrast_m", shows ? nlohmann::json(shows->width) : nlohmann::json()},
                      {"contrast", shows ? number_or_null(shows->contrast[0]) : nlohmann::json()},
                      {"contrast_uncertainty", shows ? number_or_null(shows->contrast_uncertainty) : nlohmann::json()}};
    }
    const std::vector<Check> checks = verdict.checks();

    Hdf5File h5 = results_file(out, *this, p, context);
    for (const CellRunResult& r : runs) write_cell_run(h5, r);
    write_checks(h5, checks);
    h5.close();

    Table screen({"set", "model", "W [um]", "factor", "E_s [N/m]", "dx [um]", "outcome", "entry delay [ms]",
                  "transit [ms]", "/ first factor", "max strain", "max B R0", "max |L/L0 - 1|", "past lysis",
                  "max |area drift|", "leaked"});
    nlohmann::json summary = summary_head(*this, p, context);
    summary["throat"] = {{"entry_x_m", entry}, {"exit_x_m", exit}, {"reference_width_m", reference_width}};
    summary["transit_definition"] = "time between the centroid crossing the throat's entry and its exit";
    summary["entry_delay_definition"] = "time between the cell's front and its rear crossing the throat's entry";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const Point& q = points[k];
      const ThroatPassage& t = transits[k];
      const long base = find(q.set, q.model, q.width, factors[0], q.spacing);
      const double ratio = base >= 0 ? t.transit / transits[base].transit : nan;
      const double r0 = runs[k].groups.confinement * q.width / 2.0;
      screen.add_row({q.set, q.model, Table::fixed(q.width * 1e6, 2), text_of(q.factor), Table::scientific(q.modulus, 2),
                      Table::fixed(q.spacing * 1e6, 3), outcome_of(runs[k], t),
                      Table::fixed(t.entry_delay * 1e3, 3), Table::fixed(t.transit * 1e3, 3), Table::fixed(ratio, 3),
                      Table::scientific(t.max_strain, 2), Table::scientific(t.max_bending_measure * r0, 2),
                      Table::scientific(runs[k].max_perimeter_drift, 2),
                      runs[k].max_perimeter_drift > lysis ? "yes" : "no", Table::scientific(runs[k].max_area_drift, 2),
                      std::to_string(runs[k].max_leaked)});
      nlohmann::json j = cell_run_json(runs[k]);
      j["model"] = q.model;
      j["throat_width_m"] = q.width;
      j["stiffness_factor"] = q.factor;
      j["spacing_m"] = q.spacing;
      j["bending_modulus_J"] = q.bending_modulus;
      j["body_force_m_per_s2"] = q.drive.body_force;
      j["sound_speed_m_per_s"] = q.drive.sound_speed;
      j["outcome"] = outcome_of(runs[k], t);
      j["stretched_past_lysis"] = runs[k].max_perimeter_drift > lysis;
      j["front_entry_time_s"] = number_or_null(t.front_in);
      j["rear_entry_time_s"] = number_or_null(t.rear_in);
      j["entry_delay_s"] = number_or_null(t.entry_delay);
      j["entry_time_s"] = number_or_null(t.centroid_in);
      j["exit_time_s"] = number_or_null(t.centroid_out);
      j["transit_time_s"] = number_or_null(t.transit);
      j["transit_ratio_to_first_factor"] = number_or_null(ratio);
      j["max_strain_in_throat"] = number_or_null(t.max_strain);
      j["max_bending_measure_in_throat_per_m"] = number_or_null(t.max_bending_measure);
      j["max_bending_energy_in_throat_J_per_m"] = number_or_null(t.max_bending_measure * q.bending_modulus);
      summary["runs"].push_back(j);
    }
    Table sensitivity({"set", "W [um]", "d ln t / d ln E_s", "uncertainty", "contrast", "uncertainty",
                       "passes every factor", "past lysis", "per spacing (slope)"});
    for (const Sensitivity& s : sensitivities) {
      std::string per;
      for (std::size_t i = 0; i < s.slope.size(); ++i)
        per += (i ? ", " : "") + Table::fixed(spacings[i] * 1e6, 3) + " um: " + Table::fixed(s.slope[i], 3);
      sensitivity.add_row({s.set, Table::fixed(s.width * 1e6, 2), Table::fixed(s.slope[0], 3),
                           Table::fixed(s.slope_uncertainty, 3), Table::fixed(s.contrast[0], 3),
                           Table::fixed(s.contrast_uncertainty, 3), s.passes_all ? "yes" : "no",
                           s.lysed ? "yes" : "no", per});
      nlohmann::json j{{"parameter_set", s.set},
                       {"throat_width_m", s.width},
                       {"passes_every_factor", s.passes_all},
                       {"stretched_past_lysis", s.lysed}};
      for (std::size_t i = 0; i < s.slope.size(); ++i)
        j["per_spacing"].push_back({{"spacing_m", spacings[i]},
                                    {"slope", number_or_null(s.slope[i])},
                                    {"contrast", number_or_null(s.contrast[i])}});
      j["slope"] = number_or_null(s.slope[0]);
      j["slope_uncertainty"] = number_or_null(s.slope_uncertainty);
      j["contrast"] = number_or_null(s.contrast[0]);
      j["contrast_uncertainty"] = number_or_null(s.contrast_uncertainty);
      summary["sensitivity"].push_back(j);
    }
    summary["sensitivity_factors"] = pair;
    summary["screen_contrast"] = p.real("screen_contrast");
    summary["lysis_strain"] = lysis;
    summary["stiffness_shows"] = finding;
    summary["units"] = {{"time_s", "s"}, {"x", "m"}};
    summary["checks"] = checks_json(checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    write_checks(out, checks);
    out.write_table("screen", screen, "stiffness screen: every point, its transit and the membrane in the throat");
    out.write_table("sensitivity", sensitivity,
                    "stiffness screen: d ln(transit) / d ln(E_s) and the transit contrast at each throat width");
    out.write_table("groups", cell_groups_table(runs), "stiffness screen: parameters and dimensionless groups");
    out.write_table("outcome", cell_outcome_table(runs), "stiffness screen: drifts, leaks, shape and cost of each run");
    std::cout << screen.text() << "\n" << sensitivity.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }

 private:
  static bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

  // Every point of the screen: the project's model at every set, width and factor at the largest
  // spacing, the sensitivity factors at the others, and the reference throat's models.
  static std::vector<Point> plan(const ParameterSet& p) {
    const std::vector<double> widths = p.real_list("throat_widths"), factors = p.real_list("stiffness_factors"),
                              spacings = p.real_list("spacings"), pair = p.real_list("sensitivity_factors");
    auto contains = [](const std::vector<double>& list, double v) {
      return std::any_of(list.begin(), list.end(), [&](double x) { return same(x, v); });
    };
    if (pair.size() != 2 || !(pair[1] > pair[0]))
      throw InputError("parameter 'sensitivity_factors' = '" + p.text("sensitivity_factors") +
                       "'; allowed: two factors, the second larger, both among stiffness_factors");
    for (double f : pair)
      if (!contains(factors, f))
        throw InputError("parameter 'sensitivity_factors' = '" + p.text("sensitivity_factors") + "': " + text_of(f) +
                         " is not among stiffness_factors = '" + p.text("stiffness_factors") +
                         "'; allowed: two of stiffness_factors");
    if (!contains(widths, p.real("throat_width")))
      throw InputError("parameter 'throat_widths' = '" + p.text("throat_widths") +
                       "' does not hold the reference throat, throat_width = " + p.text("throat_width") +
                       " m; allowed: a list that holds it");
    for (double w : widths)
      if (w > p.real("wide_width"))
        throw InputError("parameter 'throat_widths' = '" + p.text("throat_widths") + "': " + text_of(w) +
                         " m is wider than wide_width = " + p.text("wide_width") + " m; allowed: <= wide_width");
    std::vector<Model> models;
    for (const std::string& name : p.text_list("reference_throat_models")) {
      if (name == "none" && p.text_list("reference_throat_models").size() == 1) break;
      const auto& known = reference_throat_models();
      const auto it = std::find_if(known.begin(), known.end(), [&](const Model& m) { return m.name == name; });
      if (it == known.end())
        throw InputError("parameter 'reference_throat_models' = '" + p.text("reference_throat_models") + "': '" + name +
                         "' is unknown; allowed: springs_alone, thesis_numerics (comma-separated), or none");
      models.push_back(*it);
    }
    std::vector<Point> points;
    auto add = [&](const std::string& set, const std::string& model, double w, double f, double dx) {
      Point q{set, model, w, f, dx, f * p.real(set + ".membrane_modulus"), 0.0, "", {}};
      q.bending_modulus = (p.flag("stiffen_bending") ? f : 1.0) * p.real(set + ".bending_modulus");
      if (model != project_model.name) q.bending_modulus = 0.0;
      std::ostringstream t;
      t << set << "_" << model << "_W" << w * 1e6 << "um_x" << f << "_dx" << dx * 1e6 << "um";
      q.tag = t.str();
      q.drive = drive_of(p, q);
      points.push_back(q);
    };
    const std::vector<std::string> sets = chosen_parameter_sets(p);
    for (const std::string& set : sets)
      for (std::size_t i = 0; i < spacings.size(); ++i)
        for (double w : widths)
          for (double f : factors)
            if (i + 1 == spacings.size() || contains(pair, f)) add(set, project_model.name, w, f, spacings[i]);
    if (std::find(sets.begin(), sets.end(), "thesis") != sets.end())
      for (const Model& m : models)
        for (double f : factors) add("thesis", m.name, p.real("throat_width"), f, spacings.back());
    return points;
  }

  // The driving: the body force that gives the throat (this one, or the reference one) the
  // screen's centreline velocity, by lubrication theory (linear in the force). The pressure the
  // force builds against the throat, about rho F times the period, grows with it; the sound speed
  // grows as its square root from sound_speed for the thesis set at the reference throat, so that
  // every run keeps that density variation Delta p / (rho c^2) (Morris 1997's condition;
  // docs/physics.md section 3, "Stiffness screen"), times the set's sound_speed_factor.
  static Drive drive_of(const ParameterSet& p, const Point& q) {
    auto force_for = [&](const std::string& set, double width) {
      ParameterSet at = p;
      at.set("throat_width", text_of(width));
      const coupling::ChannelGeometry channel = contraction_geometry(at);
      const double nu = p.real(set + ".plasma_viscosity") / p.real(set + ".plasma_density");
      return p.real(set + ".throat_velocity") * channel.narrowest_width() /
             (1.5 * channel.lubrication_flow_rate(1.0, nu));
    };
    const double reference_force = force_for(q.set, p.real("throat_width"));
    const double force = p.choice("drive") == "same_pressure" ? reference_force : force_for(q.set, q.width);
    return {force, base_sound_speed(p, q.set) * std::sqrt(force / force_for("thesis", p.real("throat_width")))};
  }

  // The sound speed the set's scaling starts from: sound_speed times its sound_speed_factor.
  static double base_sound_speed(const ParameterSet& p, const std::string& set) {
    return p.real("sound_speed") * p.real(set + ".sound_speed_factor");
  }

  // The scene of one point: its width, spacing, stiffness, model and driving.
  static CellScene scene_of(const ParameterSet& p, const Point& q) {
    ParameterSet s = p;
    s.set("throat_width", text_of(q.width));
    s.set("spacing", text_of(q.spacing));
    s.set(q.set + ".membrane_modulus", text_of(q.modulus));
    s.set(q.set + ".bending_modulus", text_of(q.bending_modulus));
    if (p.integer("membrane_particles") == 0)
      s.set("membrane_particles",
            std::to_string(p.integer(q.set + ".membrane_refinement") * cell_membrane_particles(s)));
    const auto& models = reference_throat_models();
    const auto it = std::find_if(models.begin(), models.end(), [&](const Model& m) { return m.name == q.model; });
    if (it != models.end())
      for (const auto& [name, value] : it->overrides)
        s.set(name.rfind("set.", 0) == 0 ? q.set + name.substr(3) : name, value);
    s.set(q.set + ".body_force", text_of(q.drive.body_force));
    s.set("sound_speed", text_of(q.drive.sound_speed));
    // The membrane's repulsion is D = repulsion_strength rho c^2 dx^2: the same D at every width,
    // that of the set's base sound speed (the sound speed is numerical, the repulsion a force of
    // the model). The area law stands, like c, for an incompressible cytoplasm: it grows with c^2
    // from sound_speed, so that the area gives under the throat's pressure and the membrane's
    // tension no more than the thesis set's at the reference throat.
    const double c_over_base = q.drive.sound_speed / base_sound_speed(p, q.set);
    const double c_over_reference = q.drive.sound_speed / p.real("sound_speed");
    s.set("repulsion_strength", text_of(p.real("repulsion_strength") / (c_over_base * c_over_base)));
    s.set(q.set + ".area_modulus",
          text_of(s.real(q.set + ".area_modulus") * c_over_reference * c_over_reference));
    return make_cell_scene(CellSceneKind::contraction, q.set, s);
  }

};

}  // namespace

std::unique_ptr<Study> make_stiffness_screen_study() { return std::make_unique<StiffnessScreenStudy>(); }

}  // namespace studies
