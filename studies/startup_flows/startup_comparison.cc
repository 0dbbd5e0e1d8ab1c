// Study `startup-comparison` (docs/physics.md section 2): SPH against the SUNDIALS-integrated
// start-up flows between the plates, including the cases that have no series:
//   couette, poiseuille   the thesis's start-ups (their series is also compared with SUNDIALS);
//   pulsatile             Poiseuille driven by F(t) = F0 (1 + a sin(omega t));
//   two_layer             Poiseuille in two fluid layers, a lower (plasma-like) one under an upper
//                         one of viscosity and density ratios lambda and rho_u / rho_l, their
//                         interface parallel to the plates (SPH: the multiphase equation of Hu &
//                         Adams 2006, the number-density or continuity form).
// At each comparison time, every fluid particle's u against the SUNDIALS solution at its height:
// L2 and Linf relative to U_ref (docs/physics.md, error protocol), observed orders, cost.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "coupling/error_norms.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "reference_fem/startup_integration.h"
#include "reference_fem/startup_problem.h"
#include "sph/simulation.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

using reference_fem::StartupProblem;

const std::vector<std::string> all_cases{"couette", "poiseuille", "pulsatile", "two_layer"};
const std::string sundials_reference =
    "the SUNDIALS (CVODE) solution on spectral elements (reference_fem/startup_integration)";

struct CaseRun {
  std::string name;
  int resolution = 0;
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double wall_time = 0.0;
  std::vector<ComparisonAtTime> comparisons;
  std::vector<double> series_difference;  // couette, poiseuille: max |u_series - u_SUNDIALS| / U_ref per time
};

class StartupComparisonStudy : public Study {
 public:
  std::string name() const override { return "startup-comparison"; }
  std::string summary() const override {
    return "SPH start-up flows (Couette, Poiseuille, pulsatile force, two fluid layers) vs the SUNDIALS-integrated "
           "references: L2/Linf errors, orders, cost";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_text("cases", "couette,poiseuille,pulsatile,two_layer",
                   "cases to run, comma-separated: couette, poiseuille, pulsatile, two_layer");
    // Not coarser in the quick variant: at 10 across the two-layer case's lower layer (0.3 l) holds
    // 3 particles, short of the asymptotic range.
    p.declare_integer_list("resolutions", "20,40", "particles across the plates, one run each", 4, 100000);
    p.declare_real_list("times", quick ? "0.0225,0.225" : "0.0225,0.045,0.1125,0.225,1.0", "l^2/nu",
                        "comparison times in units of l^2 / nu (two_layer: the larger nu of the layers); the runs end at the last", 0.0,
                        false);
    p.declare_real("pulsation", "0.5", "", "pulsatile: a of F(t) = F0 (1 + a sin(omega t))", 0.0, true);
    p.declare_real("angular_frequency", "12.566370614359172", "rad/s", "pulsatile: omega (2 Hz)", 0.0, false);
    p.declare_real("lower_layer_fraction", "0.3", "", "two_layer: thickness of the lower layer / l (< 1)", 0.0, false,
                   1.0, true);
    p.declare_real("viscosity_ratio", "5", "", "two_layer: mu_upper / mu_lower", 0.0, false);
    p.declare_real("density_ratio", "1.05", "", "two_layer: rho_upper / rho_lower", 0.0, false);
    p.declare_choice("two_layer_density_form", "number_density",
                     "two_layer: the density form (summation smears the density jump over the support)",
                     {"number_density", "continuity"});
    p.declare_integer("elements", "8", "SUNDIALS reference: spectral elements across the gap", 1, 10000);
    p.declare_integer("degree", "12", "SUNDIALS reference: polynomial degree of each element", 1, 32);
    p.declare_real("relative_tolerance", "1e-11", "", "SUNDIALS reference: CVODE's relative tolerance", 0.0, false, 1.0,
                   false);
    declare_startup_scene_parameters(p, StartupFlowKind::poiseuille);
    p.declare_real("wall_velocity", "2.5e-5", "m/s", "couette: velocity v0 of the upper plate from t = 0", 0.0, false);
    declare_startup_checks(p, startup_checks(sundials_reference, 40, 40), quick);
    declare_check(p, sundials_against_series_check, quick);
  }

  void validate(const ParameterSet& p) const override {
    if (p.real("lower_layer_fraction") >= 1.0)
      throw InputError("parameter 'lower_layer_fraction' = '" + p.text("lower_layer_fraction") +
                       "': allowed: < 1 (the upper layer needs a thickness)");
    const std::vector<std::string> cases = chosen_cases(p);
    for (const std::string& c : cases) {
      try {
        problem(p, c).check();
        for (long n : p.integer_list("resolutions")) {
          StartupScene scene = make_scene(p, c, int(n));
          sph::Simulation s(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
        }
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string(e.what()) + " (case " + c + ")");
      }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<std::string> cases = chosen_cases(p);
    const std::vector<long> resolutions = p.integer_list("resolutions");
    const std::vector<double> times = p.real_list("times");

    double total_work = 0.0;
    for (const std::string& c : cases)
      for (long n : resolutions) {
        StartupScene scene = make_scene(p, c, int(n));
        const std::size_t size = scene.fill.particles.size();
        sph::Simulation s(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
        total_work += double(size) * std::ceil(times.back() * problem(p, c).viscous_time() / s.next_time_step());
      }
    Progress progress(total_work, name());

    std::vector<CaseRun> runs;
    nlohmann::json references;
    for (const std::string& c : cases) {
      const StartupProblem prob = problem(p, c);
      for (long n : resolutions) {
        StartupScene scene = make_scene(p, c, int(n));
        auto reference = std::make_unique<reference_fem::IntegratedStartupFlow>(prob, settings(p));
        const reference_fem::IntegratedStartupFlow& integrated = *reference;
        std::unique_ptr<reference_fem::StartupFlow> series = std::move(scene.exact);  // couette, poiseuille
        scene.exact = std::move(reference);
        sph::Simulation simulation(scene.fill.particles, scene.physics, scene.fill.domain);
        CaseRun run;
        run.name = c;
        run.resolution = int(n);
        run.particles = simulation.particles().size();
        const std::string what = c + " " + std::to_string(n) + " across";
        for (double t_scaled : times) {
          const auto start = std::chrono::steady_clock::now();
          simulation.advance_to(t_scaled * prob.viscous_time(), [&](const sph::Simulation& s) {
            progress.advance(double(s.particles().size()), what);
          });
          run.wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          run.comparisons.push_back(compare_with_series(simulation, scene));
          if (c == "couette" || c == "poiseuille") {
            const ComparisonAtTime& last = run.comparisons.back();
            const std::vector<double> u_series = series->velocity(last.y, last.time);
            double d = 0.0;
            for (std::size_t k = 0; k < u_series.size(); ++k) d = std::max(d, std::abs(u_series[k] - last.u_exact[k]));
            run.series_difference.push_back(d / prob.reference_velocity());
          }
        }
        run.steps = simulation.steps();
        references[c] = {{"problem", prob.description()},
                         {"reference", integrated.description()},
                         {"unknowns", integrated.unknowns()},
                         {"reference_velocity_m_per_s", prob.reference_velocity()},
                         {"viscous_time_s", prob.viscous_time()}};
        runs.push_back(std::move(run));
      }
    }
    progress.finish();

    const std::vector<Check> checks = check_runs(p, cases, runs);
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const CaseRun& run : runs) {
      const std::string group = run.name + "/" + resolution_tag(run.resolution);
      write_comparisons(h5, group, run.comparisons, "u_reference");
    }
    write_checks(h5, checks);
    h5.close();

    const Table errors = error_table(runs, times), cost = cost_table(runs);
    out.write_table("errors", errors, name() + ": SPH against the SUNDIALS-integrated start-up flows, relative to U_ref");
    out.write_table("cost", cost, name() + ": cost of each SPH run");
    nlohmann::json j = summary_head(*this, p, context);
    j["references"] = references;
    j["error_definition"] = "L2 = sqrt(mean over fluid particles of (u - u_ref)^2) / U_ref, Linf = max |u - u_ref| / "
                            "U_ref, u_ref the SUNDIALS solution at the particle's height";
    for (const CaseRun& run : runs) {
      nlohmann::json r{{"case", run.name},   {"resolution", run.resolution}, {"particles", run.particles},
                       {"steps", run.steps}, {"wall_time_s", run.wall_time}};
      for (std::size_t k = 0; k < run.comparisons.size(); ++k) {
        nlohmann::json e{{"time", run.comparisons[k].time},
                         {"L2", run.comparisons[k].errors.l2},
                         {"Linf", run.comparisons[k].errors.linf}};
        if (!run.series_difference.empty()) e["series_minus_sundials_over_U_ref"] = run.series_difference[k];
        r["errors"].push_back(e);
      }
      j["runs"].push_back(r);
    }
    j["observed_orders"] = nlohmann::json::array();
    for (std::size_t r = 1; r < runs.size(); ++r) {
      if (runs[r].name != runs[r - 1].name) continue;
      for (std::size_t k = 0; k < times.size(); ++k)
        j["observed_orders"].push_back(
            {{"case", runs[r].name},
             {"time", runs[r].comparisons[k].time},
             {"resolutions", {runs[r - 1].resolution, runs[r].resolution}},
             {"L2", order(runs[r - 1], runs[r], runs[r - 1].comparisons[k].errors.l2, runs[r].comparisons[k].errors.l2)},
             {"Linf", order(runs[r - 1], runs[r], runs[r - 1].comparisons[k].errors.linf,
                            runs[r].comparisons[k].errors.linf)}});
    }
    j["checks"] = checks_json(checks);
    write_checks(out, checks);
    out.write_text("summary.json", j.dump(2) + "\n");
    std::cout << errors.text() << "\n" << cost.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/\n";
    return checks;
  }

 private:
  // Every case's ladder against its SUNDIALS solution; the observed order of the cases whose plates
  // are at rest (the couette case runs the Poiseuille numerics here, whose summation density slips
  // at first order at a sliding plate: couette-convergence checks its order with the Couette
  // numerics); SUNDIALS against the series where there is one.
  std::vector<Check> check_runs(const ParameterSet& p, const std::vector<std::string>& cases,
                                const std::vector<CaseRun>& runs) const {
    Verdict verdict(p, name());
    const StartupChecks checks = startup_checks(sundials_reference, 40, 40);
    for (const std::string& c : cases) {
      std::vector<StartupRung> ladder;
      for (const CaseRun& run : runs)
        if (run.name == c) ladder.push_back({run.resolution, &run.comparisons});
      check_startup_ladder(verdict, checks, c, ladder, problem(p, c).viscous_time(), c != "couette");
      for (const CaseRun& run : runs)
        if (run.name == c)
          for (std::size_t k = 0; k < run.series_difference.size(); ++k)
            verdict.add(sundials_against_series_check,
                        c + ", n = " + std::to_string(run.resolution) + ", t = " + number(run.comparisons[k].time) +
                            " s",
                        run.series_difference[k]);
    }
    return verdict.checks();
  }

  static std::vector<std::string> chosen_cases(const ParameterSet& p) {
    std::vector<std::string> cases;
    for (const std::string& c : p.text_list("cases")) {
      if (std::find(all_cases.begin(), all_cases.end(), c) == all_cases.end() ||
          std::find(cases.begin(), cases.end(), c) != cases.end())
        throw InputError("parameter 'cases' = '" + p.text("cases") + "': '" + c +
                         "' is unknown or repeated; allowed: a comma-separated list of couette, poiseuille, pulsatile, "
                         "two_layer");
      cases.push_back(c);
    }
    return cases;
  }

  static reference_fem::StartupIntegrationSettings settings(const ParameterSet& p) {
    reference_fem::StartupIntegrationSettings s;
    s.elements = int(p.integer("elements"));
    s.degree = int(p.integer("degree"));
    s.relative_tolerance = p.real("relative_tolerance");
    return s;
  }

  // The one description of each case, read by the SPH scene and the SUNDIALS reference.
  static StartupProblem problem(const ParameterSet& p, const std::string& c) {
    const double l = p.real("channel_width"), rho = p.real("density"), nu = p.real("kinematic_viscosity");
    if (c == "couette") return StartupProblem::couette(l, rho, nu, p.real("wall_velocity"));
    StartupProblem problem = StartupProblem::poiseuille(l, rho, nu, p.real("body_force"));
    if (c == "pulsatile") {
      problem.body_force.pulsation = p.real("pulsation");
      problem.body_force.angular_frequency = p.real("angular_frequency");
    } else if (c == "two_layer") {
      const double lower = p.real("lower_layer_fraction") * l;
      problem.layers = {{lower, rho, rho * nu},
                        {l - lower, rho * p.real("density_ratio"), rho * nu * p.real("viscosity_ratio")}};
    }
    return problem;
  }

  static StartupScene make_scene(const ParameterSet& p, const std::string& c, int n) {
    StartupScene scene = make_startup_scene(c == "couette" ? StartupFlowKind::couette : StartupFlowKind::poiseuille, n, p);
    const StartupProblem prob = problem(p, c);
    scene.physics.body_force.amplitude = prob.body_force.pulsation;
    scene.physics.body_force.angular_frequency = prob.body_force.angular_frequency;
    if (c == "two_layer") {
      // Every particle takes the layer of its height (walls too: the wall rows below the lower
      // plate belong to the lower layer, those above the upper plate to the upper one).
      scene.physics.density = sph::density_form_from_string(p.choice("two_layer_density_form"));
      sph::Particles& q = scene.fill.particles;
      const double interface = scene.channel.lower_wall(0.0) + prob.layers[0].thickness;
      const double cell_area = scene.fill.spacing_x * scene.fill.spacing_y;
      for (std::size_t i = 0; i < q.size(); ++i) {
        const reference_fem::FluidLayer& layer = q.y[i] < interface ? prob.layers[0] : prob.layers[1];
        q.rho0[i] = q.rho[i] = layer.density;
        q.mu[i] = layer.dynamic_viscosity;
        q.m[i] = layer.density * cell_area;
      }
      sph::set_masses_from_number_density(q, scene.fill.domain, scene.physics.kernel, scene.physics.smoothing_length);
      scene.physics.speed_limit = 10.0 * prob.reference_velocity();
    }
    return scene;
  }

  static double order(const CaseRun& coarse, const CaseRun& fine, double e_coarse, double e_fine) {
    return coupling::observed_order(e_coarse, e_fine, double(coarse.resolution), double(fine.resolution));
  }

  static Table error_table(const std::vector<CaseRun>& runs, const std::vector<double>& times) {
    Table table({"case", "n across", "t [l^2/nu]", "L2/U_ref", "order", "Linf/U_ref", "order"});
    for (std::size_t r = 0; r < runs.size(); ++r)
      for (std::size_t k = 0; k < times.size(); ++k) {
        const coupling::ErrorNorms& e = runs[r].comparisons[k].errors;
        std::string l2_order = "-", linf_order = "-";
        if (r > 0 && runs[r - 1].name == runs[r].name) {
          const coupling::ErrorNorms& c = runs[r - 1].comparisons[k].errors;
          l2_order = Table::fixed(order(runs[r - 1], runs[r], c.l2, e.l2));
          linf_order = Table::fixed(order(runs[r - 1], runs[r], c.linf, e.linf));
        }
        table.add_row({runs[r].name, std::to_string(runs[r].resolution), Table::fixed(times[k], 4),
                       Table::scientific(e.l2), l2_order, Table::scientific(e.linf), linf_order});
      }
    return table;
  }

  static Table cost_table(const std::vector<CaseRun>& runs) {
    Table table({"case", "n across", "particles", "steps", "wall time [s]", "particle-steps/s"});
    for (const CaseRun& run : runs)
      table.add_row({run.name, std::to_string(run.resolution), std::to_string(run.particles), std::to_string(run.steps),
                     Table::fixed(run.wall_time, 2),
                     Table::scientific(double(run.particles) * double(run.steps) / run.wall_time, 2)});
    return table;
  }
};

}  // namespace

std::unique_ptr<Study> make_startup_comparison_study() { return std::make_unique<StartupComparisonStudy>(); }

}  // namespace studies
