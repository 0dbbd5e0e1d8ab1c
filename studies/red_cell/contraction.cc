// Study `contraction` (thesis section 4.2.2, figs. 4-17 to 4-20; docs/physics.md section 3):
// the red blood cell carried from the wide end of the 15 -> 5 um contraction through its throat.
// For each parameter set, each membrane modulus and each variant (the reference, and the thesis's
// viscosity and density ratios of 0.67), one run until the cell has left the throat: the shape
// sequence, the positions at 0.001 and 0.002 s, the transit time (the centroid crossing the
// throat's entry and exit) and its ratio to the reference modulus's.
#include <omp.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/scenes/cell_run.h"
#include "studies/scenes/cell_scene.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

struct Variant {
  std::string name;             // "reference" or "NAME=VALUE"
  std::string parameter, value;  // empty for the reference
};

const CheckDefinition throat_passed_check{
    "throat_passed", "the centroid's x at the end / the throat's exit x", "", BoundKind::at_least, "1", "1",
    "the throat's exit (the contraction's geometry)",
    "the study's question is the transit through the throat: a cell that has not left it has no transit time"};
const CheckDefinition transit_trend_check{
    "transit_trend", "transit time at the largest modulus / at the smallest, each set and variant", "",
    BoundKind::at_least, "0.99", "0.98", "the thesis's finding (figs. 4-19, 4-20): a stiffer cell crosses slower",
    "stiffer is not faster: the ratio is at least 1 within the timing of the crossings, two diagnostics intervals "
    "over a transit of about 2 ms (1e-5 s: 1%; quick, 2e-5 s: 2%)"};

class ContractionStudy : public Study {
 public:
  std::string name() const override { return "contraction"; }
  std::string plot_script() const override { return "plot_cell_runs.py"; }
  std::string summary() const override {
    return "the red blood cell through the 15 -> 5 um contraction (thesis figs. 4-17 to 4-20): shapes, positions, "
           "transit time against the membrane modulus, ratio-0.67 variants, both parameter sets";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::contraction, quick);
    use_implicit_viscosity_by_default(p);
    declare_cell_run_parameters(p, quick ? "0.004" : "0.03", quick ? "0.001,0.002,0.004" : "0.001,0.002,0.004,0.006",
                                quick ? "2e-5" : "1e-5");
    p.set_default("snapshots", quick ? "false" : "true");
    if (quick) {
      p.set_default("cell_x", "8e-6");  // closer to the throat: a transit within the quick run
      // The physiological cell, driven a quarter as hard, reaches the throat after 11 ms: not within
      // a quick run.
      p.set_default("parameter_sets", "thesis");
    }
    p.declare_real_list("thesis.moduli", quick ? "4e-3" : "4e-4,4e-3,2.5e-2,4e-2", "N/m",
                        "membrane moduli E_s, one run each (thesis: k = 8e2, 8e3, 5e4, 8e4 N/m^2 at 0.5 um) [thesis set]",
                        0.0, false);
    p.declare_real_list("physiological.moduli", "5e-6", "N/m", "membrane moduli E_s, one run each [physiological set]",
                        0.0, false);
    p.declare_real("thesis.reference_modulus", "4e-3", "N/m", "the modulus the transit-time ratios refer to [thesis set]",
                   0.0, false);
    p.declare_real("physiological.reference_modulus", "5e-6", "N/m",
                   "the modulus the transit-time ratios refer to [physiological set]", 0.0, false);
    p.declare_text("thesis.variants", quick ? "reference" : "reference,viscosity_ratio=0.67,density_ratio=0.67",
                   "runs at each modulus: 'reference' and NAME=VALUE of a parameter of the set (thesis fig. 4-20) "
                   "[thesis set]");
    p.declare_text("physiological.variants", "reference", "runs at each modulus, as thesis.variants [physiological set]");
    declare_cell_checks(p, quick);
    declare_check(p, throat_passed_check, quick);
    declare_check(p, transit_trend_check, quick);
  }

  void validate(const ParameterSet& p) const override {
    cell_run_options(p, "check");
    for (const std::string& set : chosen_parameter_sets(p)) {
      const std::vector<double> moduli = p.real_list(set + ".moduli");
      for (const Variant& v : variants(p, set))
        for (double modulus : moduli) {
          estimated_work(make_cell_scene(CellSceneKind::contraction, set, with(p, set, v, modulus)),
                         p.real("end_time"), tag(set, v, modulus));
        }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const double entry = p.real("wide_length") + p.real("taper_length");
    const double exit = p.real("period") - entry;
    struct Planned {
      std::string set, variant;
      double modulus;
    };
    std::vector<Planned> plan;
    std::vector<PlannedCellRun> cell_runs;
    for (const std::string& set : chosen_parameter_sets(p))
      for (const Variant& v : variants(p, set))
        for (double modulus : p.real_list(set + ".moduli")) {
          CellScene scene = make_cell_scene(CellSceneKind::contraction, set, with(p, set, v, modulus));
          const double work = estimated_work(scene, p.real("end_time"), tag(set, v, modulus));
          CellRunOptions options = cell_run_options(p, tag(set, v, modulus));
          options.stop_when = [exit](const CellDiagnostics& d, const std::vector<CellDiagnostics>&) {
            return d.centroid_x >= exit;
          };
          plan.push_back({set, v.name, modulus});
          cell_runs.push_back({std::move(scene), std::move(options), work});
        }
    // The moduli and variants are independent runs: over MPI ranks, each rank runs its share.
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<CellRunResult> runs = run_cell_scenes(std::move(cell_runs), checkpoints, out, context, name());
    if (context.rank != 0) return {};  // rank 0 writes what collects the runs

    // Transit times, and their ratio to the reference modulus's in the same set and variant.
    std::vector<double> transit(runs.size());
    for (std::size_t k = 0; k < runs.size(); ++k)
      transit[k] = crossing_time(runs[k].history, exit) - crossing_time(runs[k].history, entry);
    Verdict verdict(p, name());
    for (std::size_t k = 0; k < runs.size(); ++k) {
      check_cell_run(verdict, runs[k]);
      verdict.add(throat_passed_check, runs[k].tag, runs[k].history.back().centroid_x / exit);
    }
    // The trend: the stiffest against the softest of each set and variant run at two moduli or more.
    for (std::size_t k = 0; k < runs.size(); ++k) {
      std::size_t softest = k, stiffest = k;
      bool first = true;
      for (std::size_t j = 0; j < runs.size(); ++j) {
        if (plan[j].set != plan[k].set || plan[j].variant != plan[k].variant) continue;
        first = first && j >= k;
        if (plan[j].modulus < plan[softest].modulus) softest = j;
        if (plan[j].modulus > plan[stiffest].modulus) stiffest = j;
      }
      if (first && softest != stiffest)
        verdict.add(transit_trend_check,
                    plan[k].set + ", " + plan[k].variant + ", E_s " + number(plan[stiffest].modulus) + " / " +
                        number(plan[softest].modulus) + " N/m",
                    transit[stiffest] / transit[softest]);
    }
    const std::vector<Check> checks = verdict.checks();
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const CellRunResult& r : runs) write_cell_run(h5, r);
    write_checks(h5, checks);
    h5.close();
    auto reference_transit = [&](std::size_t k) {
      for (std::size_t j = 0; j < runs.size(); ++j)
        if (plan[j].set == plan[k].set && plan[j].variant == plan[k].variant &&
            plan[j].modulus == p.real(plan[k].set + ".reference_modulus"))
          return transit[j];
      return std::nan("");
    };
    auto position_at = [&](const CellRunResult& r, double t) {
      for (const CellDiagnostics& d : r.history)
        if (std::abs(d.time - t) <= 1e-9 * t) return d.centroid_x;
      return std::nan("");
    };
    Table table({"set", "variant", "E_s [N/m]", "x_c(0.001 s) [um]", "x_c(0.002 s) [um]", "t_entry [ms]",
                 "t_exit [ms]", "transit [ms]", "transit / reference", "max |area drift|", "leaked"});
    nlohmann::json summary = summary_head(*this, p, context);
    summary["throat"] = {{"entry_x_m", entry}, {"exit_x_m", exit}};
    summary["transit_definition"] = "time between the centroid crossing the throat's entry and its exit";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const CellRunResult& r = runs[k];
      const double t_in = crossing_time(r.history, entry), t_out = crossing_time(r.history, exit);
      const double ratio = transit[k] / reference_transit(k);
      table.add_row({plan[k].set, plan[k].variant, Table::scientific(plan[k].modulus, 2),
                     Table::fixed(position_at(r, 0.001) * 1e6, 2), Table::fixed(position_at(r, 0.002) * 1e6, 2),
                     Table::fixed(t_in * 1e3, 3), Table::fixed(t_out * 1e3, 3), Table::fixed(transit[k] * 1e3, 3),
                     Table::fixed(ratio, 3), Table::scientific(r.max_area_drift, 2), std::to_string(r.max_leaked)});
      nlohmann::json j = cell_run_json(r);
      j["variant"] = plan[k].variant;
      j["membrane_modulus_N_per_m"] = plan[k].modulus;
      j["entry_time_s"] = number_or_null(t_in);
      j["exit_time_s"] = number_or_null(t_out);
      j["transit_time_s"] = number_or_null(transit[k]);
      j["transit_ratio_to_reference"] = number_or_null(ratio);
      j["centroid_x_at_0.001_s"] = number_or_null(position_at(r, 0.001));
      j["centroid_x_at_0.002_s"] = number_or_null(position_at(r, 0.002));
      summary["runs"].push_back(j);
    }
    summary["units"] = {{"time_s", "s"}, {"x", "m"}};
    summary["checks"] = checks_json(checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    write_checks(out, checks);
    const Table groups = cell_groups_table(runs), outcome = cell_outcome_table(runs);
    out.write_table("transit", table, "contraction: positions and transit times (thesis figs. 4-18 to 4-20)");
    out.write_table("groups", groups, "contraction: parameters and dimensionless groups of each run");
    out.write_table("outcome", outcome, "contraction: drifts, leaks, shape and cost of each run");
    std::cout << table.text() << "\n" << outcome.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/"
              << (p.flag("snapshots") ? ", vtk/ (open vtk/*.pvd in ParaView)" : "") << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the runs over the ranks

 private:
  static std::vector<Variant> variants(const ParameterSet& p, const std::string& set) {
    std::vector<Variant> list;
    for (const std::string& item : p.text_list(set + ".variants")) {
      Variant v{item, "", ""};
      if (item != "reference") {
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos)
          throw InputError("parameter '" + set + ".variants': '" + item +
                           "' is neither 'reference' nor NAME=VALUE; allowed: reference, NAME=VALUE");
        v.parameter = item.substr(0, eq);
        v.value = item.substr(eq + 1);
        ParameterSet probe = p;
        try {
          probe.set(set + "." + v.parameter, v.value);
        } catch (const InputError& e) {
          throw InputError("parameter '" + set + ".variants', item '" + item + "': " + e.what());
        }
      }
      list.push_back(v);
    }
    if (list.empty()) throw InputError("parameter '" + set + ".variants' is empty; allowed: reference, NAME=VALUE");
    return list;
  }

  static ParameterSet with(const ParameterSet& p, const std::string& set, const Variant& v, double modulus) {
    ParameterSet q = p;
    std::ostringstream m;
    m << modulus;
    q.set(set + ".membrane_modulus", m.str());
    if (!v.parameter.empty()) q.set(set + "." + v.parameter, v.value);
    return q;
  }

  static std::string tag(const std::string& set, const Variant& v, double modulus) {
    std::ostringstream t;
    t << set << "_Es" << modulus << "_" << (v.parameter.empty() ? "reference" : v.parameter + v.value);
    return t.str();
  }
};

}  // namespace

std::unique_ptr<Study> make_contraction_study() { return std::make_unique<ContractionStudy>(); }

}  // namespace studies
