// `startup-reference`: the SUNDIALS-integrated startup flows against the series at the
// comparison times of docs/physics.md, then the cases without a series (pulsatile body force,
// oscillating plate, two fluid layers) against their exact long-time solutions and against a
// twice-as-tight integration, each with its cost.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "coupling/channel_geometry.h"
#include "reference_fem/channel_flow.h"
#include "reference_fem/startup_flow.h"
#include "reference_fem/startup_integration.h"
#include "reference_fem/startup_problem.h"
#include "studies/harness/provenance.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/harness/vtk_snapshot.h"

namespace studies {

namespace {

using namespace reference_fem;

const CheckDefinition sundials_check{
    "sundials", "max |u_SUNDIALS - u_ref| / U_ref over the plates, the cases without a series", "",
    BoundKind::at_most, "1e-8", "1e-8",
    "the exact long-time solution (reference_fem/startup_problem) or the same integration with twice the elements "
    "and a tenfold tighter tolerance",
    "as against the series: three orders below the SPH errors it judges, 1000 times CVODE's relative tolerance"};
const CheckDefinition fem_startup_check{
    "fem_startup", "max |u_FE - u_series| / U_ref at the centre section, divided by (dt/t)^2", "",
    BoundKind::at_most, "1", "1", "the series solution (Morris, Fox & Zhu 1997, sections 4.1-4.2)",
    "BDF2's global error after an impulsive start, whose u_tt ~ U_ref / t^2, is about (dt/t)^2 U_ref; the "
    "spatial error of 32 Q2 cells across is below it"};

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

class StartupReferenceStudy : public Study {
 public:
  std::string name() const override { return "startup-reference"; }
  std::string summary() const override {
    return "SUNDIALS (CVODE) startup flows against the series, the pulsatile, oscillating and two-layer cases, "
           "and deal.II BDF2 in the 2D channel";
  }
  bool distributed() const override { return true; }  // the deal.II cases; the 1D ones run on every rank

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_real("gap", "1e-3", "m", "distance l between the plates (docs/physics.md section 2)", 0.0, false);
    p.declare_real("kinematic_viscosity", "1e-6", "m^2/s", "nu of the fluid", 0.0, false);
    p.declare_real("density", "1e3", "kg/m^3", "rho of the fluid", 0.0, false);
    p.declare_real("wall_velocity", "2.5e-5", "m/s", "Couette: upper plate velocity v0", 0.0, false);
    p.declare_real("body_force", "2e-4", "m/s^2", "Poiseuille: body force F", 0.0, false);
    p.declare_real_list("times", "0.0225,0.045,0.1125,0.225,1.0", "l^2/nu", "comparison times", 0.0, false);
    p.declare_real("pulsation", "0.5", "", "a of F(t) = F0 (1 + a sin(omega t)) and of the oscillating plate", 0.0,
                   true);
    p.declare_real("angular_frequency", "12.566370614359172", "rad/s", "omega of the pulsation (2 Hz)", 0.0, false);
    p.declare_real("lower_layer_fraction", "0.3", "", "two layers: thickness of the lower (plasma) layer / l", 0.0,
                   false, 1.0, true);
    p.declare_real("viscosity_ratio", "5", "", "two layers: mu_upper / mu_lower", 0.0, false);
    p.declare_real("density_ratio", "1.05", "", "two layers: rho_upper / rho_lower", 0.0, false);
    p.declare_integer("elements", "8", "spectral elements across the gap", 1, 10000);
    p.declare_integer("degree", "12", "polynomial degree of each element", 1, 32);
    p.declare_real("relative_tolerance", "1e-11", "", "CVODE's relative tolerance", 0.0, false, 1.0, false);
    p.declare_real("fem_time_step", "6.25e-4", "s", "deal.II BDF2 cases: time step (the times must be multiples)",
                   0.0, false);
    p.declare_real("fem_period", "0.25e-3", "m", "deal.II BDF2 cases: period of the 2D channel", 0.0, false);
    p.declare_integer("fem_cells_across", "8", "deal.II BDF2 cases: coarse cells across the gap", 1, 1024);
    p.declare_integer("fem_refinements", "2", "deal.II BDF2 cases: global refinements", 0, 8);
    for (const CheckDefinition* d : {&sundials_against_series_check, &sundials_check, &fem_startup_check})
      declare_check(p, *d, quick);
  }

  void validate(const ParameterSet& p) const override {
    if (p.real("lower_layer_fraction") >= 1.0)
      throw InputError("lower_layer_fraction = " + std::to_string(p.real("lower_layer_fraction")) +
                       ": must be < 1 (the upper layer needs a thickness)");
    const double t_unit = p.real("gap") * p.real("gap") / p.real("kinematic_viscosity");
    for (double t : p.real_list("times")) {
      if (!reference_fem::is_whole_number_of_steps(t * t_unit, p.real("fem_time_step")))
        throw InputError("fem_time_step = " + std::to_string(p.real("fem_time_step")) + " s: every comparison time must "
                         "be a multiple of it (t = " + std::to_string(t * t_unit) + " s is not)");
    }
    try {
      fem_parameters(p, true).check();
      for (const Case& c : cases(p)) c.problem.check();
      IntegratedStartupFlow(StartupProblem::couette(p.real("gap"), p.real("density"), p.real("kinematic_viscosity"),
                                                    p.real("wall_velocity")),
                            settings(p));
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    const OutputDirectory out(context.output_directory);
    const bool writer = context.rank == 0;
    Verdict verdict(p, name());
    const double l = p.real("gap"), nu = p.real("kinematic_viscosity");
    std::vector<double> y(201);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = l * double(i) / double(y.size() - 1);

    Table table({"case", "reference", "t [l^2/nu]", "max|u-u_ref|/U_ref", "unknowns", "steps", "rhs evals",
                 "wall [s]"});
    nlohmann::json results = nlohmann::json::array();
    std::optional<Hdf5File> h5;
    if (writer) h5.emplace(results_file(out, *this, p, context));
    if (h5) h5->write("", "y", y);
    double worst_series = 0.0, slowest = 0.0;
    for (const Case& c : cases(p)) {
      IntegratedStartupFlow integrated(c.problem, settings(p));
      // The reference of the cases without a series: their exact long-time solution, or the
      // same integration with twice the elements and a tenfold tighter tolerance; one per case,
      // integrated forwards through the comparison times like `integrated`.
      std::optional<TimePeriodicSolution> exact;
      std::optional<IntegratedStartupFlow> tighter;
      if (c.exact_at_late_times) {
        exact.emplace(c.problem);
      } else if (!c.series) {
        StartupIntegrationSettings s = settings(p);
        s.relative_tolerance *= 0.1, s.elements *= 2;
        tighter.emplace(c.problem, s);
      }
      const double U = c.problem.reference_velocity(), t_unit = c.problem.viscous_time();
      nlohmann::json rows = nlohmann::json::array();
      for (double t_scaled : c.times) {
        const double t = t_scaled * t_unit;
        const std::vector<double> u = integrated.velocity(y, t);
        std::vector<double> reference;
        std::string against;
        if (c.series) {
          reference = c.series->velocity(y, t), against = "series";
        } else if (exact) {
          for (double yi : y) reference.push_back(exact->velocity(yi, t));
          against = "exact long-time";
        } else {
          reference = tighter->velocity(y, t), against = "2x elements, rtol/10";
        }
        const double difference = max_difference(u, reference) / U;
        if (c.series) worst_series = std::max(worst_series, difference);
        verdict.add(c.series ? sundials_against_series_check : sundials_check,
                    c.name + ", t = " + number(t_scaled) + " l^2/nu", difference);
        const auto s = integrated.statistics();
        rows.push_back({{"time_over_viscous_time", t_scaled}, {"reference", against},
                        {"max_difference_over_U_ref", difference}});
        table.add_row({c.name, against, Table::fixed(t_scaled, 4), Table::scientific(difference),
                       std::to_string(integrated.unknowns()), std::to_string(s.steps), std::to_string(s.rhs_evaluations),
                       Table::fixed(s.wall_seconds, 3)});
        if (h5) {
          const std::string group = c.name + "/t" + std::to_string(rows.size() - 1);
          h5->write(group, "u", u), h5->write(group, "u_reference", reference);
          h5->attribute(group, "time_s", t);
          h5->attribute(group, "reference", against);
        }
      }
      const auto s = integrated.statistics();
      slowest = std::max(slowest, s.wall_seconds);
      results.push_back({{"case", c.name},
                         {"description", integrated.description()},
                         {"U_ref_m_per_s", U},
                         {"viscous_time_s", t_unit},
                         {"comparisons", rows},
                         {"unknowns", integrated.unknowns()},
                         {"cvode_steps", s.steps},
                         {"rhs_evaluations", s.rhs_evaluations},
                         {"wall_seconds", s.wall_seconds}});
      std::cout << "startup-reference: " << c.name << " done in " << s.wall_seconds << " s\n";
    }
    // The same start-ups in the 2D channel: Taylor-Hood Q2/Q1, BDF2, against the series.
    nlohmann::json fem_results = nlohmann::json::array();
    for (bool couette : {true, false}) {
      const reference_fem::ChannelFlowParameters f = fem_parameters(p, couette);
      const std::string case_name = couette ? "fem_couette" : "fem_poiseuille";
      const std::shared_ptr<StartupFlow> series =
          couette ? std::shared_ptr<StartupFlow>(std::make_shared<CouetteSeries>(PlateFlowParameters{l, nu}, f.upper_wall_velocity))
                  : std::make_shared<PoiseuilleSeries>(PlateFlowParameters{l, nu}, f.body_force);
      const double U = series->reference_velocity(), t_unit = l * l / nu;
      std::vector<std::array<double, 2>> points;
      for (double yi : y) points.push_back({{0.5 * f.channel.period, yi}});
      std::vector<double> times_s;
      for (double t : p.real_list("times")) times_s.push_back(t * t_unit);
      reference_fem::ChannelFlow flow(f);
      nlohmann::json rows = nlohmann::json::array();
      std::optional<PvdCollection> pvd;  // rank 0 writes it
      if (writer) pvd.emplace(out.file("vtk/" + case_name + ".pvd"));
      const auto start = std::chrono::steady_clock::now();
      flow.run_transient(p.real("fem_time_step"), times_s, [&](double t) {
        std::vector<double> u;
        for (const auto& value : flow.evaluate(points)) u.push_back(value.u);
        const std::vector<double> reference = series->velocity(y, t);
        const double difference = max_difference(u, reference) / U;
        verdict.add(fem_startup_check, case_name + ", t = " + number(t / t_unit) + " l^2/nu",
                    difference / std::pow(p.real("fem_time_step") / t, 2));
        rows.push_back({{"time_over_viscous_time", t / t_unit}, {"reference", "series"},
                        {"max_difference_over_U_ref", difference}});
        const auto s = flow.statistics();
        table.add_row({case_name, "series", Table::fixed(t / t_unit, 4), Table::scientific(difference),
                       std::to_string(s.unknowns), std::to_string(s.time_steps), "-",
                       Table::fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3)});
        const std::string snapshot = case_name + "_t" + std::to_string(rows.size() - 1) + ".vtu";
        flow.write_vtu(out.file("vtk/" + snapshot), t);
        if (pvd) pvd->add(t, snapshot);
        if (h5) {
          const std::string group = case_name + "/t" + std::to_string(rows.size() - 1);
          h5->write(group, "u", u), h5->write(group, "u_reference", reference);
          h5->attribute(group, "time_s", t);
          h5->attribute(group, "reference", "series");
        }
      });
      const auto s = flow.statistics();
      fem_results.push_back({{"case", case_name},
                             {"description", "deal.II Taylor-Hood Q" + std::to_string(f.degree) + "/Q" +
                                                 std::to_string(f.degree - 1) + " in the 2D periodic channel, BDF2"},
                             {"U_ref_m_per_s", U},
                             {"time_step_s", p.real("fem_time_step")},
                             {"comparisons", rows},
                             {"unknowns", s.unknowns},
                             {"time_steps", s.time_steps},
                             {"factorisations", s.factorisations},
                             {"wall_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}});
      std::cout << "startup-reference: " << case_name << " done\n";
    }
    if (!writer) return {};
    const std::vector<Check> checks = verdict.checks();
    write_checks(*h5, checks);
    h5->close();
    nlohmann::json summary = summary_head(*this, p, context);
    summary.update({{"cases", results},
                              {"finite_element_cases", fem_results},
                              {"max_difference_to_series_over_U_ref", worst_series},
                              {"slowest_case_seconds", slowest},
                              {"gap_m", l},
                              {"kinematic_viscosity_m2_per_s", nu},
                    {"checks", checks_json(checks)}});
    write_checks(out, checks);
    out.write_table("startup_reference", table, "startup-reference: CVODE and deal.II against their references");
    out.write_text("summary.json", summary.dump(2) + "\n");
    std::cout << "\n" << table.text() << "\nmax difference to the series: " << worst_series
              << " U_ref; slowest case " << slowest << " s\nresults in " << out.root()
              << ": summary.json, results.h5, tables/, vtk/fem_couette.pvd, vtk/fem_poiseuille.pvd (ParaView)\n";
    return checks;
  }

 private:
  struct Case {
    std::string name;
    StartupProblem problem;
    std::vector<double> times;            // in units of the problem's viscous time
    std::shared_ptr<StartupFlow> series;  // where there is one
    bool exact_at_late_times = false;     // compare with TimePeriodicSolution
  };

  // The thesis' plates as a 2D periodic channel, lower wall at y = 0 as in the series.
  static reference_fem::ChannelFlowParameters fem_parameters(const ParameterSet& p, bool couette) {
    reference_fem::ChannelFlowParameters f;
    try {
      f.channel = coupling::ChannelGeometry::straight(p.real("gap"), p.real("fem_period"), 0.0);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    f.density = p.real("density");
    f.kinematic_viscosity = p.real("kinematic_viscosity");
    if (couette) f.upper_wall_velocity = p.real("wall_velocity");
    else f.body_force = p.real("body_force");
    f.cells_across = int(p.integer("fem_cells_across"));
    f.refinements = int(p.integer("fem_refinements"));
    f.solver = reference_fem::LinearSolver::direct;
    return f;
  }

  static StartupIntegrationSettings settings(const ParameterSet& p) {
    StartupIntegrationSettings s;
    s.elements = int(p.integer("elements"));
    s.degree = int(p.integer("degree"));
    s.relative_tolerance = p.real("relative_tolerance");
    return s;
  }

  static std::vector<Case> cases(const ParameterSet& p) {
    const double l = p.real("gap"), nu = p.real("kinematic_viscosity"), rho = p.real("density");
    const double v0 = p.real("wall_velocity"), F = p.real("body_force");
    const std::vector<double> times = p.real_list("times");
    const double a = p.real("pulsation"), omega = p.real("angular_frequency");
    std::vector<Case> list;
    list.push_back({"couette", StartupProblem::couette(l, rho, nu, v0), times,
                    std::make_shared<CouetteSeries>(PlateFlowParameters{l, nu}, v0), false});
    list.push_back({"poiseuille", StartupProblem::poiseuille(l, rho, nu, F), times,
                    std::make_shared<PoiseuilleSeries>(PlateFlowParameters{l, nu}, F), false});
    // The pulsatile cases at the comparison times (against a tighter integration) and after the
    // transient has decayed (t = 6 l^2/nu: exp(-6 pi^2) ~ 1e-26), against the exact solution.
    StartupProblem pulsatile = StartupProblem::poiseuille(l, rho, nu, F);
    pulsatile.body_force.pulsation = a, pulsatile.body_force.angular_frequency = omega;
    list.push_back({"pulsatile_force", pulsatile, times, nullptr, false});
    list.push_back({"pulsatile_force_periodic", pulsatile, {6.0, 6.0625, 6.125}, nullptr, true});
    StartupProblem oscillating = StartupProblem::couette(l, rho, nu, v0);
    oscillating.upper_wall_velocity.pulsation = a, oscillating.upper_wall_velocity.angular_frequency = omega;
    list.push_back({"oscillating_plate", oscillating, times, nullptr, false});
    list.push_back({"oscillating_plate_periodic", oscillating, {6.0, 6.0625, 6.125}, nullptr, true});
    StartupProblem layers;
    const double f = p.real("lower_layer_fraction");
    layers.layers = {{f * l, rho, rho * nu},
                     {(1.0 - f) * l, rho * p.real("density_ratio"), rho * nu * p.real("viscosity_ratio")}};
    layers.body_force.mean = F;
    list.push_back({"two_layers", layers, times, nullptr, false});
    // Steady after 40 viscous times of the more viscous layer (several hundred decay times).
    list.push_back({"two_layers_steady", layers, {40.0}, nullptr, true});
    return list;
  }
};

}  // namespace

std::unique_ptr<Study> make_startup_reference_study() { return std::make_unique<StartupReferenceStudy>(); }

}  // namespace studies
