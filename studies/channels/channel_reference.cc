// The finite-element reference studies of the channels: `channel-reference` and
// `contraction-reference` (one solve with probes), and `fem-convergence` (a ladder of uniform
// refinements of both channels, against the exact solution where there is one and against the
// finest mesh, with a Richardson estimate of its error, where there is none).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "coupling/channel_geometry.h"
#include "coupling/error_norms.h"
#include "studies/harness/hdf5_file.h"
#include "studies/scenes/channel_parameters.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/probe_points.h"
#include "studies/harness/provenance.h"
#include "reference_fem/channel_flow.h"
#include "reference_fem/convergence_table.h"
#include "studies/harness/study.h"
#include "studies/harness/vtk_snapshot.h"

namespace studies {

namespace {

enum class ChannelKind { straight, contraction };

// The checks of the finite-element references: exact where the solution lies in the element
// space, conservative where the element conserves exactly, convergent where there is neither.
const CheckDefinition exact_error_check{
    "exact_error", "max |u_h - u_exact| / U_max over each cell's Gauss-Lobatto points", "", BoundKind::at_most,
    "1e-10", "1e-10", "the exact parabola (plane Poiseuille-Couette flow)",
    "the exact flow lies in the Q2 velocity space, so the error is the solve's round-off (about 1e-13 here); 1e-10 "
    "leaves three orders for larger meshes"};
const CheckDefinition exact_flow_rate_check{
    "exact_flow_rate", "|Q_h - Q_exact| / Q_exact", "", BoundKind::at_most, "1e-10", "1e-10",
    "the exact flow rate F W^3 / (12 nu) + v_u W / 2", "the same round-off as the velocity's"};
const CheckDefinition stretch_flux_check{
    "stretch_flux", "max over the stretches between knots of |Q_stretch - Q_mean| / Q_mean", "", BoundKind::at_most,
    "1e-10", "1e-10", "the flux averaged over the whole period",
    "Taylor-Hood conserves the flux averaged over a stretch between mesh lines exactly ((psi, div u_h) = 0 for the "
    "pressure function ramping across it): what is left is the linear solve's tolerance (1e-12)"};
const CheckDefinition flow_rate_order_check{
    "flow_rate_order", "observed order of the flow rate from the three finest levels", "", BoundKind::at_least, "3",
    "3", "the finest mesh of the ladder",
    "the flow rate is a linear functional, of order 2k = 4 for Q2 once the re-entrant corners are graded; on "
    "uniform meshes the corner singularity holds it to 1.5"};
const CheckDefinition flow_rate_richardson_check{
    "flow_rate_richardson", "Richardson estimate of the finest level's flow-rate error, relative", "",
    BoundKind::at_most, "1e-6", "1e-6", "the finest mesh of the ladder",
    "a reference three orders more accurate than the SPH flow rates it judges (they differ from it by 1e-3 and "
    "more), stated at 4 refinements and scaled by the order 4, 16 per refinement fewer"};
const CheckDefinition probe_richardson_check{
    "probe_richardson", "Richardson estimate of the finest level's largest probe velocity error / U_throat", "",
    BoundKind::at_most, "1e-5", "1e-3", "the finest mesh of the ladder",
    "a reference more accurate than the SPH profiles it judges (their errors are 1e-2 U_throat at 10 across the "
    "throat and more): three orders at 4 refinements; the quick ladder's finest (2 refinements, its probes not yet "
    "in the asymptotic range next to the corners) one order"};
constexpr int richardson_bound_refinements = 4;  // the refinements the Richardson bounds are stated at

void declare_channel_parameters(ParameterSet& p, ChannelKind kind) {
  if (kind == ChannelKind::straight) {  // the parachute channel of docs/physics.md section 3
    p.declare_real("channel_width", "10e-6", "m", "distance between the walls", 0.0, false);
    p.declare_real("channel_length", "40e-6", "m", "period of the channel in x", 0.0, false);
    p.declare_real("body_force", "80", "m/s^2", "driving body force along x (80: U_max = 1 mm/s)", 0.0, true);
    p.declare_real_unbounded("upper_wall_velocity", "0", "m/s", "velocity of the upper wall along x (Couette)");
  } else {  // docs/physics.md section 3, thesis section 4.2.2
    declare_contraction_lengths(p);
    p.declare_real("body_force", "100", "m/s^2", "driving body force along x", 0.0, true);
  }
  p.declare_real("kinematic_viscosity", "1e-6", "m^2/s", "nu of the fluid (plasma)", 0.0, false);
  p.declare_real("density", "1e3", "kg/m^3", "rho of the fluid", 0.0, false);
}

void declare_solver_parameters(ParameterSet& p) {
  p.declare_integer("degree", "2", "velocity degree k of Taylor-Hood Q(k)/Q(k-1)", 2, 6);
  p.declare_integer("cells_across", "4", "coarse cells across the channel", 1, 1024);
  p.declare_integer("corner_refinements", "6",
                    "local refinements of the coarse mesh at re-entrant wall corners (the throat's ends)", 0, 10);
  p.declare_choice("equations", "navier_stokes", "steady equations solved (Newton for Navier-Stokes)",
                   {"navier_stokes", "stokes"});
  p.declare_choice("solver", "automatic", "linear solver: MUMPS, FGMRES with a block preconditioner, or "
                   "MUMPS up to direct_solver_limit unknowns", {"automatic", "direct", "krylov"});
  p.declare_integer("direct_solver_limit", "1000000", "largest system the automatic choice solves directly", 1,
                    1000000000L);
  p.declare_real("linear_tolerance", "1e-12", "", "Krylov solver: residual relative to the right-hand side", 0.0,
                 false, 1.0, true);
}

coupling::ChannelGeometry make_geometry(const ParameterSet& p, ChannelKind kind) {
  try {
    if (kind == ChannelKind::straight) {
      const double w = p.real("channel_width");
      return coupling::ChannelGeometry::straight(w, p.real("channel_length"), -0.5 * w);
    }
    return contraction_geometry(p);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

reference_fem::ChannelFlowParameters make_flow_parameters(const ParameterSet& p, ChannelKind kind, int refinements) {
  reference_fem::ChannelFlowParameters f;
  f.channel = make_geometry(p, kind);
  f.density = p.real("density");
  f.kinematic_viscosity = p.real("kinematic_viscosity");
  f.body_force = p.real("body_force");
  if (kind == ChannelKind::straight) f.upper_wall_velocity = p.real("upper_wall_velocity");
  f.degree = int(p.integer("degree"));
  f.cells_across = int(p.integer("cells_across"));
  f.refinements = refinements;
  f.corner_refinements = int(p.integer("corner_refinements"));
  f.equations = p.choice("equations") == "stokes" ? reference_fem::FlowEquations::stokes
                                                  : reference_fem::FlowEquations::navier_stokes;
  const std::string solver = p.choice("solver");
  f.solver = solver == "direct"   ? reference_fem::LinearSolver::direct
             : solver == "krylov" ? reference_fem::LinearSolver::krylov
                                  : reference_fem::LinearSolver::automatic;
  f.direct_solver_limit = static_cast<unsigned long>(p.integer("direct_solver_limit"));
  f.linear_tolerance = p.real("linear_tolerance");
  try {
    f.check();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return f;
}

// The exact flow of the straight channel: Poiseuille plus Couette, u = F/(2 nu) (y - y_l)(y_u - y)
// + v_u (y - y_l) / W (the lower wall at rest).
std::array<double, 2> straight_exact(const reference_fem::ChannelFlowParameters& f, double y) {
  const double yl = f.channel.lower_wall(0.0), W = f.channel.width(0.0);
  return {{f.body_force / (2.0 * f.kinematic_viscosity) * (y - yl) * (yl + W - y) +
               f.upper_wall_velocity * (y - yl) / W,
           0.0}};
}

// Q = int u dy of that exact flow.
double straight_flow_rate(const reference_fem::ChannelFlowParameters& f) {
  const double W = f.channel.width(0.0);
  return f.body_force * W * W * W / (12.0 * f.kinematic_viscosity) + 0.5 * f.upper_wall_velocity * W;
}

// The largest relative difference of the flux averaged over a stretch between successive knots from
// the mean over the period (collective: every rank calls it).
double stretch_flux_difference(const reference_fem::ChannelFlow& flow, const reference_fem::ChannelShape& channel) {
  const double Q = flow.mean_flow_rate();
  double difference = 0.0;
  for (std::size_t k = 0; k + 1 < channel.knot_x.size(); ++k)
    difference = std::max(difference,
                          std::abs(flow.averaged_flow_rate(channel.knot_x[k], channel.knot_x[k + 1]) - Q) / std::abs(Q));
  return difference;
}

// The velocity scale errors are normalised by: U_max of the straight channel's exact flow, the
// centreline velocity in the middle of the throat of the contraction.
double reference_velocity(const reference_fem::ChannelFlow& flow, const reference_fem::ChannelFlowParameters& f,
                          ChannelKind kind) {
  if (kind == ChannelKind::straight) {
    const double yl = f.channel.lower_wall(0.0), W = f.channel.width(0.0);
    double u_max = std::abs(f.upper_wall_velocity);
    for (int i = 0; i <= 1000; ++i) u_max = std::max(u_max, std::abs(straight_exact(f, yl + W * i / 1000.0)[0]));
    return u_max;
  }
  return std::abs(flow.evaluate({{{0.5 * f.channel.period, f.channel.centre_y}}})[0].u);
}

// Profiles across the channel at a few stations, for results.h5 and the plots.
std::vector<double> profile_stations(const reference_fem::ChannelShape& channel, ChannelKind kind) {
  if (kind == ChannelKind::straight) return {0.0, 0.5 * channel.period};
  return {0.0, 10e-6 / 50e-6 * channel.period, 0.5 * channel.period};  // x = 0, 10, 25 um (docs/physics.md)
}

std::vector<std::array<double, 2>> section_points(const reference_fem::ChannelShape& channel, double x, int n) {
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i <= n; ++i)
    points.push_back({{x, channel.lower_wall(x) + channel.width(x) * i / n}});
  return points;
}

nlohmann::json statistics_json(const reference_fem::ChannelFlowStatistics& s) {
  return {{"cells", s.cells},
          {"unknowns", s.unknowns},
          {"velocity_unknowns", s.velocity_unknowns},
          {"pressure_unknowns", s.pressure_unknowns},
          {"mpi_ranks", s.ranks},
          {"newton_iterations", s.newton_iterations},
          {"linear_iterations", s.linear_iterations},
          {"factorisations", s.factorisations},
          {"linear_solver", s.linear_solver},
          {"setup_seconds", s.setup_seconds},
          {"assembly_seconds", s.assembly_seconds},
          {"solve_seconds", s.solve_seconds},
          {"final_newton_residual", s.final_residual}};
}


// ---------------------------------------------------------------------------------------------
class ChannelReferenceStudy : public Study {
 public:
  explicit ChannelReferenceStudy(ChannelKind kind) : kind_(kind) {}
  std::string name() const override {
    return kind_ == ChannelKind::straight ? "channel-reference" : "contraction-reference";
  }
  std::string summary() const override {
    return kind_ == ChannelKind::straight
               ? "deal.II Taylor-Hood solve of the straight periodic channel, with probes and its exact error"
               : "deal.II Taylor-Hood solve of the 15 -> 5 um contraction, with probes and flow rates";
  }
  bool distributed() const override { return true; }
  std::string plot_script() const override { return "plot_channel_reference.py"; }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_channel_parameters(p, kind_);
    declare_solver_parameters(p);
    p.declare_integer("refinements", quick ? "2" : (kind_ == ChannelKind::straight ? "3" : "4"),
                      "global refinements of the coarse mesh", 0, 10);
    p.declare_text("probe_points", "none",
                   "CSV file of points 'x,y' (m) where (u, v, p) is written to probes.csv; none: no probes");
    if (kind_ == ChannelKind::straight) {
      declare_check(p, exact_error_check, quick);
      declare_check(p, exact_flow_rate_check, quick);
    } else {
      declare_check(p, stretch_flux_check, quick);
    }
  }

  void validate(const ParameterSet& p) const override {
    const auto f = make_flow_parameters(p, kind_, int(p.integer("refinements")));
    if (p.text("probe_points") != "none") read_probe_points(p.text("probe_points"), f.channel);
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    const auto f = make_flow_parameters(p, kind_, int(p.integer("refinements")));
    Verdict verdict(p, name());
    std::vector<std::array<double, 2>> probes;
    if (p.text("probe_points") != "none") probes = read_probe_points(p.text("probe_points"), f.channel);
    const bool writer = context.rank == 0;
    const OutputDirectory out(context.output_directory);

    reference_fem::ChannelFlow flow(f);
    flow.run();
    flow.write_vtu(out.file("vtk/solution.vtu"), 0.0);
    const auto statistics = flow.statistics();
    const double U_ref = reference_velocity(flow, f, kind_);
    const double Q = flow.mean_flow_rate();
    nlohmann::json summary;  // its head (summary_head) is added when it is written, with the wall time
    summary.update({{"channel", make_geometry(p, kind_).name},
                    {"mean_flow_rate_m2_per_s", Q},
                    {"solver", statistics_json(statistics)}});
    if (kind_ == ChannelKind::straight) {
      const auto error = flow.velocity_error([&](double, double y) { return straight_exact(f, y); });
      summary["U_max_m_per_s"] = U_ref;
      summary["max_velocity_error_over_U_max"] = error.max / U_ref;
      summary["rms_velocity_error_over_U_max"] = error.rms / U_ref;
      verdict.add(exact_error_check, "", error.max / U_ref);
      verdict.add(exact_flow_rate_check, "", std::abs(Q - straight_flow_rate(f)) / std::abs(straight_flow_rate(f)));
    } else {
      summary["throat_centre_velocity_m_per_s"] = U_ref;
      summary["Reynolds_number_throat"] = U_ref * f.channel.width(0.5 * f.channel.period) / f.kinematic_viscosity;
      verdict.add(stretch_flux_check, "", stretch_flux_difference(flow, f.channel));
    }
    // Q(x) at the profile stations and knots: equal to the mean up to the discretisation error.
    std::vector<double> stations = f.channel.knot_x;
    const std::vector<double> rates = flow.flow_rates(stations);
    double spread = 0.0;
    for (double q : rates) spread = std::max(spread, std::abs(q - Q) / std::abs(Q));
    summary["section_flow_rate_spread_relative"] = spread;

    std::vector<reference_fem::PointValue> probe_values;
    if (!probes.empty()) probe_values = flow.evaluate(probes);
    std::vector<std::vector<reference_fem::PointValue>> profiles;
    for (double x : profile_stations(f.channel, kind_)) profiles.push_back(flow.evaluate(section_points(f.channel, x, 100)));

    if (!writer) return {};
    const std::vector<Check> checks = verdict.checks();
    summary["checks"] = checks_json(checks);
    PvdCollection(out.file("vtk/solution.pvd")).add(0.0, "solution.vtu");
    if (!probes.empty()) out.write_text("probes.csv", probe_csv(probe_values));
    Hdf5File h5 = results_file(out, *this, p, context);
    h5.write("sections", "x", stations);
    h5.write("sections", "flow_rate", rates);
    h5.attribute("sections", "mean_flow_rate", Q);
    for (std::size_t k = 0; k < profiles.size(); ++k) {
      const std::string group = "profiles/x" + std::to_string(k);
      std::vector<double> y, u, v, pressure;
      for (const auto& value : profiles[k]) y.push_back(value.y), u.push_back(value.u), v.push_back(value.v), pressure.push_back(value.p);
      h5.write(group, "y", y), h5.write(group, "u", u), h5.write(group, "v", v), h5.write(group, "p", pressure);
      h5.attribute(group, "x", profiles[k].front().x);
    }
    write_checks(h5, checks);
    h5.close();
    write_checks(out, checks);
    summary.update(summary_head(*this, p, context));
    out.write_text("summary.json", summary.dump(2) + "\n");
    std::cout << name() << ": " << statistics.unknowns << " unknowns on " << statistics.ranks << " rank(s), "
              << statistics.linear_solver << ", " << statistics.newton_iterations << " Newton step(s); Q = " << Q
              << " m^2/s";
    if (kind_ == ChannelKind::straight)
      std::cout << ", max |u - u_exact| / U_max = " << summary["max_velocity_error_over_U_max"].get<double>();
    std::cout << "\nresults in " << out.root() << ": summary.json, results.h5, "
              << (probes.empty() ? "" : "probes.csv, ") << "vtk/solution.pvd (ParaView)\n";
    return checks;
  }

 private:
  ChannelKind kind_;
};

// ---------------------------------------------------------------------------------------------
class FemConvergenceStudy : public Study {
 public:
  std::string name() const override { return "fem-convergence"; }
  std::string summary() const override {
    return "deal.II mesh convergence of both channels: exact errors, Richardson estimates, flow rates, cost";
  }
  bool distributed() const override { return true; }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_channel_parameters(p, ChannelKind::contraction);
    declare_solver_parameters(p);
    p.declare_real("channel_width", "10e-6", "m", "straight channel: distance between the walls", 0.0, false);
    p.declare_real("channel_length", "40e-6", "m", "straight channel: period in x", 0.0, false);
    p.declare_real("straight_body_force", "80", "m/s^2", "straight channel: body force (80: U_max = 1 mm/s)", 0.0,
                   true);
    p.declare_integer_list("straight_refinements", quick ? "0,1" : "0,1,2,3", "refinement ladder, straight channel",
                           0, 10);
    p.declare_integer_list("contraction_refinements", quick ? "0,1,2" : "0,1,2,3,4",
                           "refinement ladder, contraction (the finest is the reference)", 0, 10);
    p.declare_text("probe_points", "none",
                   "CSV file of points 'x,y' (m) in the contraction compared across the ladder (their values on "
                   "the finest mesh go to probes.csv); none: 11 sections x 9 heights");
    for (const CheckDefinition* d : {&exact_error_check, &exact_flow_rate_check, &stretch_flux_check,
                                     &flow_rate_order_check, &flow_rate_richardson_check, &probe_richardson_check})
      declare_check(p, *d, quick);
  }

  void validate(const ParameterSet& p) const override {
    make_flow_parameters(straight_parameters(p), ChannelKind::straight, 0);
    make_flow_parameters(p, ChannelKind::contraction, 0);
    if (p.integer_list("contraction_refinements").size() < 3)
      throw InputError("contraction_refinements: needs at least three levels (the finest is the reference, "
                       "two more give an order)");
    if (p.text("probe_points") != "none")
      read_probe_points(p.text("probe_points"), make_flow_parameters(p, ChannelKind::contraction, 0).channel);
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    const bool writer = context.rank == 0;
    const OutputDirectory out(context.output_directory);
    nlohmann::json summary;  // its head (summary_head) is added when it is written, with the wall time
    Verdict verdict(p, name());
    std::optional<Hdf5File> h5;
    if (writer) h5.emplace(results_file(out, *this, p, context));

    // 1. The straight channel: the exact solution is in the Taylor-Hood space.
    reference_fem::ConvergenceTable straight;
    nlohmann::json straight_json = nlohmann::json::array();
    const ParameterSet sp = straight_parameters(p);
    double worst_straight = 0.0;
    for (long r : p.integer_list("straight_refinements")) {
      const auto f = make_flow_parameters(sp, ChannelKind::straight, int(r));
      reference_fem::ChannelFlow flow(f);
      flow.run();
      const auto s = flow.statistics();
      const double U = reference_velocity(flow, f, ChannelKind::straight);
      const auto error = flow.velocity_error([&](double, double y) { return straight_exact(f, y); });
      const double Q_exact = straight_flow_rate(f);
      const double Q_error = std::abs(flow.mean_flow_rate() - Q_exact) / std::abs(Q_exact);
      worst_straight = std::max(worst_straight, error.max / U);
      verdict.add(exact_error_check, "straight, " + std::to_string(r) + " refinements", error.max / U);
      verdict.add(exact_flow_rate_check, "straight, " + std::to_string(r) + " refinements", Q_error);
      straight.add_value("refinements", static_cast<unsigned long long>(r));
      straight.add_value("cells", static_cast<unsigned long long>(s.cells));
      straight.add_value("unknowns", static_cast<unsigned long long>(s.unknowns));
      straight.add_value("max error/U_max", error.max / U);
      straight.add_value("rms error/U_max", error.rms / U);
      straight.add_value("Q rel. error", Q_error);
      straight.add_value("assembly [s]", s.assembly_seconds, 3, false);
      straight.add_value("solve [s]", s.solve_seconds, 3, false);
      straight_json.push_back({{"refinements", r},
                               {"max_velocity_error_over_U_max", error.max / U},
                               {"rms_velocity_error_over_U_max", error.rms / U},
                               {"flow_rate_relative_error", Q_error},
                               {"solver", statistics_json(s)}});
      std::cout << "fem-convergence: straight channel, " << r << " refinements: " << s.unknowns
                << " unknowns, max error " << error.max / U << " U_max\n";
    }
    summary["straight"] = {{"levels", straight_json}, {"max_velocity_error_over_U_max", worst_straight}};

    // 2. The contraction: no exact solution; the finest mesh is the reference.
    const auto ladder = p.integer_list("contraction_refinements");
    struct Level {
      long refinements;
      reference_fem::ChannelFlowStatistics statistics;
      double flow_rate, spread, throat_velocity;
      std::vector<reference_fem::PointValue> probes;
    };
    std::vector<Level> levels;
    const auto f0 = make_flow_parameters(p, ChannelKind::contraction, 0);
    const std::vector<std::array<double, 2>> probes =
        p.text("probe_points") == "none" ? probe_grid(f0.channel) : read_probe_points(p.text("probe_points"), f0.channel);
    for (long r : ladder) {
      const auto f = make_flow_parameters(p, ChannelKind::contraction, int(r));
      reference_fem::ChannelFlow flow(f);
      flow.run();
      Level level{r, flow.statistics(), flow.mean_flow_rate(), 0.0, 0.0, flow.evaluate(probes)};
      level.throat_velocity = reference_velocity(flow, f, ChannelKind::contraction);
      for (double q : flow.flow_rates(f.channel.knot_x))
        level.spread = std::max(level.spread, std::abs(q - level.flow_rate) / level.flow_rate);
      verdict.add(stretch_flux_check, "contraction, " + std::to_string(r) + " refinements",
                  stretch_flux_difference(flow, f.channel));
      std::cout << "fem-convergence: contraction, " << r << " refinements: " << level.statistics.unknowns
                << " unknowns, Q = " << level.flow_rate << " m^2/s, solve " << level.statistics.solve_seconds
                << " s\n";
      if (r == ladder.back()) flow.write_vtu(out.file("vtk/contraction_finest.vtu"), 0.0);
      levels.push_back(std::move(level));
    }
    const Level& finest = levels.back();
    const double U_throat = finest.throat_velocity;
    auto probe_difference = [&](const Level& level) {
      double d = 0.0;
      for (std::size_t i = 0; i < probes.size(); ++i)
        d = std::max(d, std::hypot(level.probes[i].u - finest.probes[i].u, level.probes[i].v - finest.probes[i].v));
      return d / U_throat;
    };
    // deal.II ConvergenceTables: every level (flow rate, the spread of the section fluxes, cost),
    // and every level but the finest against the finest, with the observed orders.
    reference_fem::ConvergenceTable contraction, against_finest;
    nlohmann::json contraction_json = nlohmann::json::array();
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const Level& l = levels[k];
      const double dq = std::abs(l.flow_rate - finest.flow_rate) / finest.flow_rate, dp = probe_difference(l);
      const bool direct = l.statistics.linear_solver.rfind("direct", 0) == 0;
      contraction.add_value("refinements", static_cast<unsigned long long>(l.refinements));
      contraction.add_value("cells", static_cast<unsigned long long>(l.statistics.cells));
      contraction.add_value("unknowns", static_cast<unsigned long long>(l.statistics.unknowns));
      contraction.add_value("Q [m^2/s]", l.flow_rate, 10);
      contraction.add_value("Q(x) spread", l.spread);
      contraction.add_value("Newton", static_cast<unsigned long long>(l.statistics.newton_iterations));
      contraction.add_value("solver", direct ? std::string("MUMPS")
                                             : "FGMRES(" + std::to_string(l.statistics.linear_iterations) + ")");
      contraction.add_value("assembly [s]", l.statistics.assembly_seconds, 2, false);
      contraction.add_value("solve [s]", l.statistics.solve_seconds, 2, false);
      if (k + 1 < levels.size()) {
        against_finest.add_value("refinements", static_cast<unsigned long long>(l.refinements));
        against_finest.add_value("unknowns", static_cast<unsigned long long>(l.statistics.unknowns));
        against_finest.add_value("dQ/Q_fine", dq);
        against_finest.add_value("probe diff/U_throat", dp);
      }
      contraction_json.push_back({{"refinements", l.refinements},
                                  {"mean_flow_rate_m2_per_s", l.flow_rate},
                                  {"flow_rate_difference_to_finest_relative", dq},
                                  {"max_probe_difference_to_finest_over_U_throat", dp},
                                  {"section_flow_rate_spread_relative", l.spread},
                                  {"throat_centre_velocity_m_per_s", l.throat_velocity},
                                  {"solver", statistics_json(l.statistics)}});
    }
    contraction.evaluate_rates("Q(x) spread");
    against_finest.evaluate_rates("dQ/Q_fine");
    against_finest.evaluate_rates("probe diff/U_throat");
    // Richardson: with the observed order q from the three finest levels, the finest level's
    // error is about |f_n - f_{n-1}| / (2^q - 1).
    const Level &a = levels[levels.size() - 3], &b = levels[levels.size() - 2];
    const double q_order = coupling::observed_order(std::abs(a.flow_rate - b.flow_rate),
                                                    std::abs(b.flow_rate - finest.flow_rate), 1.0, 2.0);
    const double q_estimate = std::abs(b.flow_rate - finest.flow_rate) / (std::pow(2.0, q_order) - 1.0) / finest.flow_rate;
    double probe_ab = 0.0, probe_bf = 0.0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      probe_ab = std::max(probe_ab, std::hypot(a.probes[i].u - b.probes[i].u, a.probes[i].v - b.probes[i].v));
      probe_bf = std::max(probe_bf, std::hypot(b.probes[i].u - finest.probes[i].u, b.probes[i].v - finest.probes[i].v));
    }
    const double p_order = coupling::observed_order(probe_ab, probe_bf, 1.0, 2.0);
    const double p_estimate = probe_bf / (std::pow(2.0, p_order) - 1.0) / U_throat;
    const std::string richardson_where = "contraction, levels " + std::to_string(a.refinements) + ", " +
                                         std::to_string(b.refinements) + ", " + std::to_string(finest.refinements);
    const double fewer = double(richardson_bound_refinements - finest.refinements);
    verdict.add(flow_rate_order_check, richardson_where, q_order);
    verdict.add(flow_rate_richardson_check, richardson_where, q_estimate, std::pow(16.0, fewer));
    verdict.add(probe_richardson_check, richardson_where, p_estimate);
    summary["contraction"] = {{"levels", contraction_json},
                              {"reference", "the finest mesh, " + std::to_string(finest.refinements) + " refinements"},
                              {"probe_points", probes.size()},
                              {"flow_rate_order", q_order},
                              {"flow_rate_richardson_error_of_finest_relative", q_estimate},
                              {"probe_order", p_order},
                              {"probe_richardson_error_of_finest_over_U_throat", p_estimate},
                              {"throat_centre_velocity_m_per_s", U_throat}};
    if (!writer) return {};
    const std::vector<Check> checks = verdict.checks();
    summary["checks"] = checks_json(checks);
    write_checks(*h5, checks);
    write_checks(out, checks);
    PvdCollection(out.file("vtk/contraction_finest.pvd")).add(0.0, "contraction_finest.vtu");
    for (const Level& l : levels) {
      const std::string group = "contraction/r" + std::to_string(l.refinements);
      std::vector<double> u, v, pressure;
      for (const auto& value : l.probes) u.push_back(value.u), v.push_back(value.v), pressure.push_back(value.p);
      h5->write(group, "probe_u", u), h5->write(group, "probe_v", v), h5->write(group, "probe_p", pressure);
      h5->attribute(group, "mean_flow_rate", l.flow_rate);
      h5->attribute(group, "unknowns", double(l.statistics.unknowns));
    }
    std::vector<double> px, py;
    for (const auto& point : probes) px.push_back(point[0]), py.push_back(point[1]);
    h5->write("contraction", "probe_x", px), h5->write("contraction", "probe_y", py);
    if (p.text("probe_points") != "none") out.write_text("probes.csv", probe_csv(finest.probes));
    h5->close();
    out.write_table("straight", straight, "fem-convergence: straight channel, Taylor-Hood against the exact flow");
    out.write_table("contraction", contraction, "fem-convergence: contraction, every level");
    out.write_table("contraction_against_finest", against_finest,
                "fem-convergence: contraction against the finest mesh: dQ = abs(Q - Q_fine), probe diff = max over the probes of abs(u - u_fine)");
    summary.update(summary_head(*this, p, context));
    out.write_text("summary.json", summary.dump(2) + "\n");
    std::cout << "\n" << straight.text() << "\n" << contraction.text() << "\n" << against_finest.text()
              << "\nflow rate: order " << q_order
              << ", Richardson error of the finest " << q_estimate << " (relative); probes: order " << p_order
              << ", Richardson error of the finest " << p_estimate << " U_throat\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/, vtk/contraction_finest.pvd\n";
    return checks;
  }

 private:
  // The straight channel's parameters under the names make_flow_parameters reads.
  static ParameterSet straight_parameters(const ParameterSet& p) {
    ParameterSet s;
    declare_channel_parameters(s, ChannelKind::straight);
    declare_solver_parameters(s);
    for (const char* name : {"channel_width", "channel_length", "kinematic_viscosity", "density", "degree",
                             "cells_across", "corner_refinements", "equations", "solver", "direct_solver_limit", "linear_tolerance"})
      s.set(name, value_of(p, name));
    s.set("body_force", value_of(p, "straight_body_force"));
    return s;
  }
  static std::string value_of(const ParameterSet& p, const std::string& name) {
    for (const auto& parameter : p.all())
      if (parameter.name == name) return parameter.value;
    throw InputError("internal: no parameter " + name);
  }

  // Where the contraction's solutions are compared: 11 sections (ends, tapers, throat) x 9
  // heights, strictly inside the walls.
  static std::vector<std::array<double, 2>> probe_grid(const reference_fem::ChannelShape& channel) {
    std::vector<std::array<double, 2>> points;
    for (int i = 0; i <= 10; ++i) {
      const double x = channel.period * i / 10.0;
      for (int j = 1; j <= 9; ++j) points.push_back({{x, channel.lower_wall(x) + channel.width(x) * j / 10.0}});
    }
    return points;
  }
};

}  // namespace

std::unique_ptr<Study> make_channel_reference_study() {
  return std::make_unique<ChannelReferenceStudy>(ChannelKind::straight);
}
std::unique_ptr<Study> make_contraction_reference_study() {
  return std::make_unique<ChannelReferenceStudy>(ChannelKind::contraction);
}
std::unique_ptr<Study> make_fem_convergence_study() { return std::make_unique<FemConvergenceStudy>(); }

}  // namespace studies
