// Study `apparent-viscosity` (docs/physics.md section 3, "Suspensions"): the suspension of study
// `suspension` over channel widths and hematocrits, one run per point spread over the MPI ranks;
// at each point the relative apparent viscosity, H_T / H_D and the cell-free layer averaged over
// the steady windows, beside the in-vitro laws of a tube of the channel's width (Pries et al.
// 1992, 1990), and the laws' curves over the diameter for the plots; the relative viscosity must
// rise with the hematocrit at every width (docs/verification/blood.md).
#include <cmath>
#include <limits>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/blood/blood_laws.h"
#include "studies/blood/steady_suspension.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/scenes/cell_run.h"
#include "studies/scenes/suspension_run.h"
#include "studies/scenes/suspension_scene.h"

namespace studies {

namespace {

const CheckDefinition rises_check{
    "viscosity_rises_with_hematocrit",
    "at each width, the least of mu_rel(H_next) (1 - spread) - mu_rel(H) (1 + spread) over consecutive hematocrits",
    "", BoundKind::at_least, "0", "0", "the same channel at the next lower hematocrit",
    "more cells dissipate more: blood's apparent viscosity rises with its hematocrit at every diameter (Pries et al. "
    "1992); a rise within the windows' spread is no evidence of it"};

std::string text_of(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

struct Point {
  std::string set, tag;
  double width = 0.0, hematocrit = 0.0;
};

class ApparentViscosityStudy : public Study {
 public:
  std::string name() const override { return "apparent-viscosity"; }
  std::string summary() const override {
    return "red-cell suspensions over channel width and hematocrit: relative apparent viscosity, H_T / H_D and "
           "cell-free layer at each point beside the in-vitro laws (the Fåhræus and Fåhræus-Lindqvist effects)";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_suspension_scene_parameters(p, quick);
    use_implicit_viscosity_by_default(p);
    p.set_default("parameter_sets", "physiological");
    if (quick) p.set_default("channel_length", "40e-6");
    p.declare_real_list("channel_widths", quick ? "10e-6,20e-6" : "5e-6,10e-6,20e-6,40e-6", "m",
                        "channel widths W of the sweep (each a whole number of spacings; channel_width is not used)",
                        0.0, false);
    p.declare_real_list("hematocrits", quick ? "0.1,0.2" : "0.1,0.2,0.3", "",
                        "target 2D hematocrits of the sweep, increasing (hematocrit is not used)", 0.0, false);
    // As the suspension study: four windows of 5 ms after 10 ms.
    declare_cell_run_parameters(p, quick ? "0.005" : "0.03", quick ? "0.005" : "0.03", quick ? "5e-5" : "1e-4");
    p.set_default("snapshots", "false");
    declare_suspension_averaging(p, quick);
    declare_check(p, rises_check, quick);
  }

  void validate(const ParameterSet& p) const override {
    suspension_run_options(p, "check");
    validate_suspension_averaging(p);
    for (const Point& q : plan(p)) estimated_work(scene_of(p, q), p.real("end_time"), q.tag);
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<Point> points = plan(p);
    std::vector<PlannedSuspensionRun> runs_planned;
    for (const Point& q : points) {
      SuspensionScene scene = scene_of(p, q);
      const double work = estimated_work(scene, p.real("end_time"), q.tag);
      runs_planned.push_back({std::move(scene), suspension_run_options(p, q.tag), work});
    }
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<SuspensionRunResult> runs =
        run_suspension_scenes(std::move(runs_planned), checkpoints, out, context, name());
    if (context.rank != 0) return {};

    Verdict verdict(p, name());
    nlohmann::json summary = summary_head(*this, p, context);
    std::vector<double> targets;
    for (const Point& q : points) targets.push_back(q.hematocrit);
    const SuspensionFindings found = find_steady_suspensions(runs, targets, p, verdict, summary);
    // The rise with the hematocrit at each set and width (the plan's order: hematocrits innermost).
    const std::vector<double> hematocrits = p.real_list("hematocrits");
    if (hematocrits.size() > 1)
      for (std::size_t first = 0; first < points.size(); first += hematocrits.size()) {
        double least = std::numeric_limits<double>::infinity();
        for (std::size_t k = first; k + 1 < first + hematocrits.size(); ++k) {
          const WindowAverage &low = found.steady[k]["relative_viscosity"],
                              &high = found.steady[k + 1]["relative_viscosity"];
          least = std::min(least, high.mean * (1.0 - high.spread) - low.mean * (1.0 + low.spread));
        }
        verdict.add(rises_check, points[first].set + ", W " + number(points[first].width * 1e6) + " um", least);
      }
    // The laws' curves over the diameter at each hematocrit, for the plots.
    for (double h : hematocrits) {
      nlohmann::json curve{{"hematocrit", h}};
      for (int k = 0; k <= 60; ++k) {
        const double d = 3.0 * std::pow(100.0 / 3.0, k / 60.0);  // 3 to 100 um
        curve["diameter_um"].push_back(d);
        curve["relative_viscosity_pries_1992"].push_back(pries_1992_relative_viscosity(d, h));
        curve["tube_over_discharge_pries_1990"].push_back(pries_1990_tube_over_discharge(d, h));
      }
      summary["in_vitro_curves"].push_back(curve);
    }
    const std::vector<Check> checks = verdict.checks();
    write_suspension_results(out, *this, p, context, runs, found, checks, summary, "apparent viscosity");
    std::cout << found.laws_table.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/" << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the points over the ranks

 private:
  // Every set, width and hematocrit, the hematocrits innermost.
  static std::vector<Point> plan(const ParameterSet& p) {
    std::vector<Point> points;
    for (const std::string& set : chosen_parameter_sets(p))
      for (double w : p.real_list("channel_widths"))
        for (double h : p.real_list("hematocrits")) {
          if (!(h < 1.0))
            throw InputError("parameter 'hematocrits' = '" + p.text("hematocrits") + "': " + text_of(h) +
                             "; allowed: each below 1");
          std::ostringstream tag;
          tag << set << "_W" << w * 1e6 << "um_H" << h;
          points.push_back({set, tag.str(), w, h});
        }
    return points;
  }

  // The point's suspension; what its scene refuses names the sweep's parameters too.
  static SuspensionScene scene_of(const ParameterSet& p, const Point& q) {
    ParameterSet s = p;
    s.set("channel_width", text_of(q.width));
    s.set("hematocrit", text_of(q.hematocrit));
    try {
      return make_suspension_scene(q.set, s);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (the point " + q.tag +
                       " of parameters 'channel_widths' and 'hematocrits')");
    }
  }
};

}  // namespace

std::unique_ptr<Study> make_apparent_viscosity_study() { return std::make_unique<ApparentViscosityStudy>(); }

}  // namespace studies
