// Study `contraction-flow` (docs/physics.md sections 3-5): steady flow without a cell through
// the 15 -> 5 um contraction, SPH at a ladder of resolutions against the deal.II Navier-Stokes
// reference on the same channel description. For each resolution:
//   - the field error: every fluid particle's velocity against the FE velocity at its position
//     (volume-weighted L2 and the maximum, relative to U_ref, the FE centreline velocity in the
//     middle of the throat), written per particle to VTK as `velocity_fem` and `velocity_error`;
//   - velocity profiles across the channel at x = 0, 10, 25 um (the wide end, the taper, the
//     throat): the particles' velocity by kernel interpolation (MLS by default) at the
//     Gauss-Legendre points of each section against the FE velocity at the same points;
//   - flow rates: the mean flux over the period, sum V_i u_i / L, against the FE's, and each
//     section's Q(x) = int u dy;
//   - the observed orders between successive resolutions; and whether the run was steady (the
//     mean flux's change over the last fifth of the run).
#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/scenes/contraction_flow_scene.h"
#include "coupling/error_norms.h"
#include "coupling/particle_interpolation.h"
#include "coupling/velocity_profile.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "reference_fem/channel_flow.h"
#include "sph/simulation.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/harness/vtk_snapshot.h"

namespace studies {

namespace {

struct ProfileComparison {
  coupling::VelocityProfile sph, fem;
  coupling::ErrorNorms errors;  // of the velocity vector, quadrature-weighted, relative to U_ref
};

struct ResolutionRun {
  long throat_particles = 0;
  double spacing = 0.0, smoothing_length = 0.0, time_step = 0.0;
  std::size_t particles = 0, fluid_particles = 0;
  std::uint64_t steps = 0, pair_interactions = 0, viscous_solves = 0, viscous_iterations = 0;
  double wall_time = 0.0;
  std::vector<double> flux_times, mean_flux;  // the run's mean flux history (m^2/s)
  double steady_change = 0.0;                 // |Q(end) - Q(0.8 end)| / Q(end)
  double mean_flow_rate = 0.0;                // sum V_i u_i / L at the end
  FieldComparison field;
  std::vector<ProfileComparison> profiles;
};

double mean_flux(const sph::Simulation& s) {
  const sph::Particles& p = s.particles();
  double flux = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::fluid) flux += p.m[i] / p.rho[i] * p.vx[i];
  return flux / s.domain().period_x;
}

double relative_difference(double a, double reference) { return (a - reference) / reference; }

const std::string fem_reference = "deal.II Taylor-Hood Q2/Q1 steady Navier-Stokes on the same channel";
// The ladders of the full and the quick variant; their finest resolutions state the checks' bounds.
const char* const full_ladder = "5,10,20";
const char* const quick_ladder = "5,10";
const ContractionChecks checks_against_mesh = contraction_checks(20, 10);
const CheckDefinition field_order_check{
    "field_order", "observed order of the field L2 error between successive resolutions", "", BoundKind::at_least,
    "1.5", "1.5", fem_reference,
    "second order in dx at fixed h/dx, less 0.5 for the pre-asymptotic range; the corners' singularity enters the "
    "maximum, not the L2"};
const CheckDefinition steady_flux_check{
    "steady", "|Q(end) - Q(0.8 end)| / Q(end) of the mean flux", "", BoundKind::at_most, "1e-3", "1e-3",
    "the run's own flux a fifth of the run earlier",
    "the comparison is with the steady flow: the flux must be steady to a tenth of the 1% differences it judges"};

class ContractionFlowStudy : public Study {
 public:
  std::string name() const override { return "contraction-flow"; }
  std::string summary() const override {
    return "steady flow through the 15 -> 5 um contraction: SPH at three resolutions vs deal.II, field, "
           "profile and flow-rate errors, orders";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_integer_list("throat_particles", quick ? quick_ladder : full_ladder,
                           "particles across the 5 um throat, one SPH run each (spacing = throat_width / n)", 2,
                           10000);
    p.declare_real("end_time", quick ? "4e-4" : "1e-3", "s",
                   "time the flow runs from rest (the slowest viscous mode of the wide end decays as "
                   "exp(-pi^2 nu t / W^2), W^2 / (pi^2 nu) = 23 us)",
                   0.0, false);
    p.declare_real("flux_interval", "1e-5", "s", "interval of the mean-flux history (steadiness)", 0.0, false);
    p.declare_real_list("profile_x", "0,10e-6,25e-6", "m",
                        "sections where velocity profiles are compared (docs/physics.md: the wide end, the taper, the "
                        "throat)",
                        0.0, true);
    p.declare_integer("profile_points", "32", "Gauss-Legendre points across each section", 2, 10000);
    p.declare_choice("interpolation", "moving_least_squares",
                     "how the particles' velocity is read at the profile points (coupling/particle_interpolation)",
                     {"moving_least_squares", "shepard"});
    p.declare_integer("fem_degree", "2", "velocity degree k of the deal.II reference's Taylor-Hood Q(k)/Q(k-1)", 2, 6);
    p.declare_integer("fem_refinements", quick ? "2" : "3",
                      "global refinements of the reference's coarse mesh (3: 1.8e5 unknowns, flow rate within 4e-8 "
                      "of the finest in fem-convergence)",
                      0, 8);
    p.declare_integer("fem_corner_refinements", "6", "local refinements of the reference's mesh at the throat's corners",
                      0, 10);
    p.declare_flag("snapshots", true, "write the particles with the FE velocity and the error to VTK at the end");
    declare_contraction_flow_scene_parameters(p);
    for (const CheckDefinition* d : {&checks_against_mesh.flow_rate, &checks_against_mesh.field,
                                     &checks_against_mesh.profile, &field_order_check, &steady_flux_check})
      declare_check(p, *d, quick);
  }

  void validate(const ParameterSet& p) const override {
    const coupling::ChannelGeometry channel = make_contraction_flow_scene(spacing(p, p.integer_list("throat_particles").front()), p).channel;
    for (double x : p.real_list("profile_x"))
      if (x >= channel.period) {
        std::ostringstream m;
        m << "parameter 'profile_x' = '" << p.text("profile_x") << "': " << x
          << " m is outside the period; allowed: 0 <= x < " << channel.period << " m";
        throw InputError(m.str());
      }
    if (p.real("flux_interval") > p.real("end_time"))
      throw InputError("parameter 'flux_interval' = '" + p.text("flux_interval") +
                       "' is longer than end_time = " + p.text("end_time") + " s; allowed: <= end_time");
    for (long n : p.integer_list("throat_particles")) {
      ContractionFlowScene scene = make_contraction_flow_scene(spacing(p, n), p);
      try {
        sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string(e.what()) + " (at " + std::to_string(n) + " particles across the throat)");
      }
    }
    try {
      fem_parameters(p, channel).check();
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<long> resolutions = p.integer_list("throat_particles");
    const double end_time = p.real("end_time");
    const bool snapshots = p.flag("snapshots");

    // The reference: deal.II on the same channel description, fluid and force.
    const coupling::ChannelGeometry channel = make_contraction_flow_scene(spacing(p, resolutions.front()), p).channel;
    const reference_fem::ChannelFlowParameters fem = fem_parameters(p, channel);
    reference_fem::ChannelFlow flow(fem);
    flow.run();
    if (snapshots) {
      flow.write_vtu(out.file("vtk/fem_contraction.vtu"), end_time);
      // The steady flow, at the time the SPH runs are compared with it.
      PvdCollection(out.file("vtk/fem_contraction.pvd")).add(end_time, "fem_contraction.vtu");
    }
    const double U_ref = throat_centre_velocity(flow, channel);
    const double fem_flow_rate = flow.mean_flow_rate();
    const std::vector<double> profile_x = p.real_list("profile_x");
    const std::vector<double> fem_section_rates = flow.flow_rates(profile_x);
    // The FE profiles, the same for every resolution: every section's points in one evaluation.
    std::vector<coupling::VelocityProfile> fem_profiles;
    std::vector<std::array<double, 2>> profile_points;
    for (double x : profile_x) {
      fem_profiles.push_back(coupling::section_points(channel, x, int(p.integer("profile_points"))));
      for (double y : fem_profiles.back().y) profile_points.push_back({{x, y}});
    }
    {
      const std::vector<reference_fem::PointValue> values = flow.evaluate(profile_points);
      std::size_t next = 0;
      for (coupling::VelocityProfile& profile : fem_profiles)
        for (std::size_t k = 0; k < profile.y.size(); ++k, ++next) {
          profile.u[k] = values[next].u;
          profile.v[k] = values[next].v;
        }
    }

    // Every SPH run set up first: their time steps size the progress bar.
    std::vector<ContractionFlowScene> scenes;
    std::vector<std::unique_ptr<sph::Simulation>> simulations;
    double total_work = 0.0;
    for (long n : resolutions) {
      scenes.push_back(make_contraction_flow_scene(spacing(p, n), p));
      ContractionFlowScene& s = scenes.back();
      simulations.push_back(std::make_unique<sph::Simulation>(s.fill.particles, s.physics, s.fill.domain));
      total_work += double(simulations.back()->particles().size()) * std::ceil(end_time / simulations.back()->next_time_step());
    }
    Progress progress(total_work, name());
    const coupling::InterpolationMethod method = p.choice("interpolation") == "shepard"
                                                     ? coupling::InterpolationMethod::shepard
                                                     : coupling::InterpolationMethod::moving_least_squares;

    std::vector<ResolutionRun> runs;
    for (std::size_t r = 0; r < resolutions.size(); ++r) {
      sph::Simulation& simulation = *simulations[r];
      const ContractionFlowScene& scene = scenes[r];
      ResolutionRun run;
      run.throat_particles = resolutions[r];
      run.spacing = scene.spacing;
      run.smoothing_length = scene.physics.smoothing_length;
      run.time_step = simulation.next_time_step();
      run.particles = simulation.particles().size();
      run.fluid_particles = simulation.particles().count(sph::Kind::fluid);
      const std::string what = std::to_string(run.throat_particles) + " across the throat";

      // The start-up from rest to end_time, the mean flux recorded on the way.
      const double interval = p.real("flux_interval");
      const long stops = std::lround(std::ceil(end_time / interval * (1.0 - 1e-12)));
      run.flux_times.push_back(0.0);
      run.mean_flux.push_back(mean_flux(simulation));
      for (long k = 1; k <= stops; ++k) {
        const double t = std::min(end_time, double(k) * interval);
        const auto start = std::chrono::steady_clock::now();
        simulation.advance_to(t, [&](const sph::Simulation& s) { progress.advance(double(s.particles().size()), what); });
        run.wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        run.flux_times.push_back(simulation.time());
        run.mean_flux.push_back(mean_flux(simulation));
      }
      run.steps = simulation.steps();
      run.pair_interactions = simulation.pair_interactions();
      run.viscous_solves = simulation.viscous_solves();
      run.viscous_iterations = simulation.viscous_iterations();
      run.mean_flow_rate = run.mean_flux.back();
      run.steady_change = std::abs(run.mean_flux.back() - flux_at(run, 0.8 * end_time)) / std::abs(run.mean_flux.back());

      // The field: every fluid particle against the FE velocity at its position.
      const sph::Particles& particles = simulation.particles();
      run.field = compare_with_fem(simulation, flow, U_ref);

      // The profiles: interpolated from the particles at the sections' Gauss points.
      const coupling::ParticleInterpolator interpolator = coupling::ParticleInterpolator::of_fluid(
          particles, simulation.domain(), scene.physics.kernel, scene.physics.smoothing_length);
      const std::vector<double> u_fluid = coupling::ParticleInterpolator::fluid_values(particles, particles.vx);
      const std::vector<double> v_fluid = coupling::ParticleInterpolator::fluid_values(particles, particles.vy);
      for (const coupling::VelocityProfile& fem_profile : fem_profiles) {
        ProfileComparison c;
        c.sph = coupling::interpolate_profile(fem_profile, interpolator, u_fluid, v_fluid, method);
        c.fem = fem_profile;
        c.errors = coupling::relative_vector_errors(c.sph.u, c.sph.v, c.fem.u, c.fem.v, c.sph.weight, U_ref);
        run.profiles.push_back(std::move(c));
      }

      if (snapshots) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        PointArray reference{"velocity_fem", 3, std::vector<double>(3 * particles.size(), nan)};
        PointArray error{"velocity_error", 3, std::vector<double>(3 * particles.size(), nan)};
        const FieldComparison& f = run.field;
        for (std::size_t k = 0; k < f.particle.size(); ++k) {
          const std::size_t i = f.particle[k];
          reference.values[3 * i] = f.u_fem[k], reference.values[3 * i + 1] = f.v_fem[k], reference.values[3 * i + 2] = 0.0;
          error.values[3 * i] = f.u[k] - f.u_fem[k], error.values[3 * i + 1] = f.v[k] - f.v_fem[k];
          error.values[3 * i + 2] = 0.0;
        }
        const std::string stem = "sph_" + resolution_tag(run.throat_particles);
        write_particle_snapshot(out.file("vtk/" + stem + ".vtp"), particles, simulation.time(), {reference, error});
        // What ParaView (and postprocess/paraview_render.py) opens.
        PvdCollection(out.file("vtk/" + stem + ".pvd")).add(simulation.time(), stem + ".vtp");
      }
      runs.push_back(std::move(run));
    }
    progress.finish();

    // The finest run against the mesh; every run steady; the order between successive runs.
    Verdict verdict(p, name());
    const ResolutionRun& finest = runs.back();
    const std::string at_finest = "n = " + std::to_string(finest.throat_particles);
    verdict.add(checks_against_mesh.flow_rate, at_finest,
                std::abs(relative_difference(finest.mean_flow_rate, fem_flow_rate)));
    verdict.add(checks_against_mesh.field, at_finest, finest.field.errors.l2);
    for (std::size_t k = 0; k < profile_x.size(); ++k)
      verdict.add(checks_against_mesh.profile, at_finest + ", x = " + number(profile_x[k]) + " m",
                  finest.profiles[k].errors.l2);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const ResolutionRun& run = runs[r];
      verdict.add(steady_flux_check, "n = " + std::to_string(run.throat_particles), run.steady_change);
      if (r > 0)
        verdict.add(field_order_check, "n = " + std::to_string(runs[r - 1].throat_particles) + " -> " +
                                           std::to_string(run.throat_particles),
                    order(runs[r - 1], run, runs[r - 1].field.errors.l2, run.field.errors.l2));
    }
    const std::vector<Check> checks = verdict.checks();
    write_hdf5(results_file(out, *this, p, context), runs, profile_x, fem_section_rates, checks);
    write_checks(out, checks);
    const Table rates = flow_rate_table(runs, profile_x, fem_flow_rate, fem_section_rates);
    const Table errors = error_table(runs, profile_x);
    const Table cost = cost_table(runs);
    out.write_table("flow_rate", rates, name() + ": SPH flow rates against deal.II");
    out.write_table("errors", errors, name() + ": SPH velocity against deal.II, relative to U_ref");
    out.write_table("cost", cost, name() + ": cost of each SPH run");
    nlohmann::json j = summary(p, context, runs, flow, U_ref, fem_flow_rate, profile_x, fem_section_rates);
    j["checks"] = checks_json(checks);
    out.write_text("summary.json", j.dump(2) + "\n");
    std::cout << "reference: deal.II Q" << fem.degree << "/Q" << fem.degree - 1 << ", "
              << flow.statistics().unknowns << " unknowns; U_ref = " << U_ref << " m/s\n"
              << rates.text() << "\n" << errors.text() << "\n" << cost.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/"
              << (snapshots ? ", vtk/ (sph_nNNN.vtp beside fem_contraction.vtu in ParaView)" : "") << "\n";
    return checks;
  }

 private:
  static double spacing(const ParameterSet& p, long throat_particles) {
    return p.real("throat_width") / double(throat_particles);
  }

  static reference_fem::ChannelFlowParameters fem_parameters(const ParameterSet& p,
                                                             const coupling::ChannelGeometry& channel) {
    return contraction_flow_reference(channel, p, int(p.integer("fem_degree")), int(p.integer("fem_refinements")),
                                      int(p.integer("fem_corner_refinements")));
  }

  // The mean flux at time t, linear between the recorded times.
  static double flux_at(const ResolutionRun& run, double t) {
    for (std::size_t k = 1; k < run.flux_times.size(); ++k)
      if (run.flux_times[k] >= t) {
        const double a = run.flux_times[k - 1], b = run.flux_times[k];
        return run.mean_flux[k - 1] + (t - a) / (b - a) * (run.mean_flux[k] - run.mean_flux[k - 1]);
      }
    return run.mean_flux.back();
  }

  static double order(const ResolutionRun& coarse, const ResolutionRun& fine, double e_coarse, double e_fine) {
    return coupling::observed_order(e_coarse, e_fine, double(coarse.throat_particles), double(fine.throat_particles));
  }

  static Table flow_rate_table(const std::vector<ResolutionRun>& runs, const std::vector<double>& profile_x,
                               double fem_flow_rate, const std::vector<double>& fem_section_rates) {
    std::vector<std::string> headers{"n throat", "dx [um]", "Q SPH [m^2/s]", "Q FE [m^2/s]", "(Q - Q_FE)/Q_FE"};
    for (double x : profile_x) headers.push_back("Q(" + Table::fixed(x * 1e6, 1) + " um) rel. diff");
    headers.push_back("steady change");
    Table table(headers);
    for (const auto& run : runs) {
      std::vector<std::string> row{std::to_string(run.throat_particles), Table::fixed(run.spacing * 1e6, 3),
                                   Table::scientific(run.mean_flow_rate, 5), Table::scientific(fem_flow_rate, 5),
                                   Table::scientific(relative_difference(run.mean_flow_rate, fem_flow_rate), 2)};
      for (std::size_t k = 0; k < profile_x.size(); ++k)
        row.push_back(Table::scientific(relative_difference(run.profiles[k].sph.flow_rate(), fem_section_rates[k]), 2));
      row.push_back(Table::scientific(run.steady_change, 1));
      table.add_row(row);
    }
    return table;
  }

  static Table error_table(const std::vector<ResolutionRun>& runs, const std::vector<double>& profile_x) {
    std::vector<std::string> headers{"n throat", "field L2", "order", "field Linf", "order"};
    for (double x : profile_x) {
      headers.push_back("x=" + Table::fixed(x * 1e6, 1) + " L2");
      headers.push_back("order");
    }
    Table table(headers);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const ResolutionRun& run = runs[r];
      auto order_cell = [&](double coarse, double fine) {
        return r == 0 ? std::string("-") : Table::fixed(order(runs[r - 1], run, coarse, fine));
      };
      std::vector<std::string> row{std::to_string(run.throat_particles), Table::scientific(run.field.errors.l2, 2),
                                   order_cell(r ? runs[r - 1].field.errors.l2 : 0.0, run.field.errors.l2),
                                   Table::scientific(run.field.errors.linf, 2),
                                   order_cell(r ? runs[r - 1].field.errors.linf : 0.0, run.field.errors.linf)};
      for (std::size_t k = 0; k < profile_x.size(); ++k) {
        row.push_back(Table::scientific(run.profiles[k].errors.l2, 2));
        row.push_back(order_cell(r ? runs[r - 1].profiles[k].errors.l2 : 0.0, run.profiles[k].errors.l2));
      }
      table.add_row(row);
    }
    return table;
  }

  static Table cost_table(const std::vector<ResolutionRun>& runs) {
    Table table({"n throat", "particles", "dt [s]", "steps", "wall time [s]", "particle-steps/s"});
    for (const auto& run : runs)
      table.add_row({std::to_string(run.throat_particles), std::to_string(run.particles),
                     Table::scientific(run.time_step, 3), std::to_string(run.steps), Table::fixed(run.wall_time, 2),
                     Table::scientific(double(run.particles) * double(run.steps) / run.wall_time, 2)});
    return table;
  }

  static void write_hdf5(Hdf5File h5, const std::vector<ResolutionRun>& runs,
                         const std::vector<double>& profile_x, const std::vector<double>& fem_section_rates,
                         const std::vector<Check>& checks) {
    h5.write("fem", "profile_x", profile_x);
    h5.write("fem", "section_flow_rates", fem_section_rates);
    for (const auto& run : runs) {
      const std::string g = "sph/" + resolution_tag(run.throat_particles);
      h5.attribute(g, "spacing_m", run.spacing);
      h5.attribute(g, "smoothing_length_m", run.smoothing_length);
      h5.write(g, "flux_times", run.flux_times);
      h5.write(g, "mean_flux", run.mean_flux);
      const FieldComparison& f = run.field;
      for (const auto& [name, values] : {std::pair{"x", &f.x}, {"y", &f.y}, {"u", &f.u}, {"v", &f.v},
                                         {"u_fem", &f.u_fem}, {"v_fem", &f.v_fem}, {"volume", &f.volume}})
        h5.write(g + "/field", name, *values);
      for (std::size_t k = 0; k < run.profiles.size(); ++k) {
        const ProfileComparison& c = run.profiles[k];
        const std::string pg = g + "/profiles/x" + std::to_string(k);
        h5.attribute(pg, "x_m", c.sph.x);
        h5.write(pg, "y", c.sph.y);
        h5.write(pg, "weight", c.sph.weight);
        h5.write(pg, "u_sph", c.sph.u);
        h5.write(pg, "v_sph", c.sph.v);
        h5.write(pg, "u_fem", c.fem.u);
        h5.write(pg, "v_fem", c.fem.v);
      }
    }
    write_checks(h5, checks);
    h5.close();
  }

  nlohmann::json summary(const ParameterSet& p, const RunContext& context, const std::vector<ResolutionRun>& runs,
                         const reference_fem::ChannelFlow& flow, double U_ref, double fem_flow_rate,
                         const std::vector<double>& profile_x, const std::vector<double>& fem_section_rates) const {
    nlohmann::json j = summary_head(*this, p, context);
    const reference_fem::ChannelFlowStatistics s = flow.statistics();
    j["reference"] = {{"solver", "deal.II Taylor-Hood, steady Navier-Stokes"},
                      {"unknowns", s.unknowns},
                      {"cells", s.cells},
                      {"mean_flow_rate_m2_per_s", fem_flow_rate},
                      {"profile_x_m", profile_x},
                      {"section_flow_rates_m2_per_s", fem_section_rates},
                      {"solve_seconds", s.solve_seconds}};
    j["reference_velocity_m_per_s"] = U_ref;
    j["error_definition"] =
        "field: L2 = sqrt(sum_i V_i |u_i - u_FE(x_i)|^2 / sum_i V_i) / U_ref over the fluid particles, Linf = max "
        "|u_i - u_FE(x_i)| / U_ref (vector norms); profiles: the same with the Gauss-Legendre weights of the section "
        "and the particles' velocity interpolated at its points; U_ref = the FE centreline velocity in the middle of "
        "the throat; flow rates: (Q_SPH - Q_FE) / Q_FE";
    for (const auto& run : runs) {
      nlohmann::json r;
      r["throat_particles"] = run.throat_particles;
      r["spacing_m"] = run.spacing;
      r["smoothing_length_m"] = run.smoothing_length;
      r["particles"] = run.particles;
      r["fluid_particles"] = run.fluid_particles;
      r["time_step_s"] = run.time_step;
      r["steps"] = run.steps;
      r["wall_time_s"] = run.wall_time;
      r["pair_interactions"] = run.pair_interactions;
      r["particle_steps_per_s"] = double(run.particles) * double(run.steps) / run.wall_time;
      r["viscous_solves"] = run.viscous_solves;
      r["viscous_iterations"] = run.viscous_iterations;
      r["steady_change"] = run.steady_change;
      r["mean_flow_rate_m2_per_s"] = run.mean_flow_rate;
      r["flow_rate_difference"] = relative_difference(run.mean_flow_rate, fem_flow_rate);
      r["field_errors"] = {{"L2", run.field.errors.l2}, {"Linf", run.field.errors.linf}};
      for (std::size_t k = 0; k < run.profiles.size(); ++k)
        r["profiles"].push_back(
            {{"x_m", profile_x[k]},
             {"L2", run.profiles[k].errors.l2},
             {"Linf", run.profiles[k].errors.linf},
             {"flow_rate_m2_per_s", run.profiles[k].sph.flow_rate()},
             {"flow_rate_difference", relative_difference(run.profiles[k].sph.flow_rate(), fem_section_rates[k])}});
      j["runs"].push_back(r);
    }
    j["observed_orders"] = nlohmann::json::array();
    for (std::size_t r = 1; r < runs.size(); ++r) {
      nlohmann::json o;
      o["throat_particles"] = {runs[r - 1].throat_particles, runs[r].throat_particles};
      o["field_L2"] = order(runs[r - 1], runs[r], runs[r - 1].field.errors.l2, runs[r].field.errors.l2);
      o["field_Linf"] = order(runs[r - 1], runs[r], runs[r - 1].field.errors.linf, runs[r].field.errors.linf);
      o["flow_rate"] = order(runs[r - 1], runs[r], std::abs(relative_difference(runs[r - 1].mean_flow_rate, fem_flow_rate)),
                             std::abs(relative_difference(runs[r].mean_flow_rate, fem_flow_rate)));
      for (std::size_t k = 0; k < profile_x.size(); ++k)
        o["profile_L2"].push_back(order(runs[r - 1], runs[r], runs[r - 1].profiles[k].errors.l2, runs[r].profiles[k].errors.l2));
      j["observed_orders"].push_back(o);
    }
    j["units"] = {{"errors", "1 (relative to U_ref)"}, {"flow rates", "m^2/s per unit depth"}, {"times", "s"}};
    return j;
  }
};

}  // namespace

std::unique_ptr<Study> make_contraction_flow_study() { return std::make_unique<ContractionFlowStudy>(); }

}  // namespace studies
