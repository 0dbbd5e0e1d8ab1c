// Study `long-run`: a million steps of the Poiseuille start-up (docs/physics.md
// section 2), far past its steady state, watching what must not drift: the fluid's volume sum
// m / rho (the weakly compressible fluid must not creep; its mass, sum m, the particles carry
// unchanged), the total momentum once steady (body force and wall drag in balance) against the
// series' steady momentum, the momentum across the channel (zero), the error against the series,
// and the process's resident memory (no growth: no allocation inside a step). Beside it the same
// number of steps of a doubly periodic box of fluid with random velocities and no walls or force,
// whose total momentum the pairwise-antisymmetric SPH forces conserve to round-off. A benchmark
// run, not a test: its quick variant is short.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "coupling/error_norms.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "sph/simulation.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

// Resident memory of this process (kB), from /proc/self/statm.
double resident_kilobytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / 1024.0;
}

struct Sample {
  std::uint64_t steps = 0;
  double time = 0.0, volume = 0.0, momentum_x = 0.0, momentum_y = 0.0, l2 = 0.0, resident_kb = 0.0;
};

Sample sample(const sph::Simulation& simulation, const StartupScene& scene) {
  Sample s;
  s.steps = simulation.steps();
  s.time = simulation.time();
  const sph::Particles& p = simulation.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sph::is_wall(p.kind[i])) continue;
    s.volume += p.m[i] / p.rho[i];
    s.momentum_x += p.m[i] * p.vx[i];
    s.momentum_y += p.m[i] * p.vy[i];
  }
  s.l2 = compare_with_series(simulation, scene).errors.l2;
  s.resident_kb = resident_kilobytes();
  return s;
}

// A doubly periodic box of 20 x 20 water particles 10 um apart, lattice positions jittered by 3%
// of the spacing, velocity components uniform in +-1 mm/s (Mach 0.05), no walls, no force: the
// scene of the momentum-conservation test of the core (tests/sph/test_simulation.cc).
sph::Simulation periodic_box() {
  const int n = 20;
  const double dx = 1e-5, rho0 = 1e3, mu = 1e-3;
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> shift(-0.03 * dx, 0.03 * dx), velocity(-1e-3, 1e-3);
  sph::Particles p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = p.add(sph::Kind::fluid, (i + 0.5) * dx + shift(random), (j + 0.5) * dx + shift(random),
                                  rho0 * dx * dx, rho0, mu);
      p.vx[k] = velocity(random);
      p.vy[k] = velocity(random);
    }
  sph::Physics physics;
  physics.kernel = sph::KernelType::quintic_spline;
  physics.smoothing_length = dx;
  physics.sound_speed = 2e-2;
  physics.reference_density = rho0;
  physics.equation_of_state = sph::EquationOfState::relative;
  return sph::Simulation(std::move(p), physics, {0.0, n * dx, 0.0, n * dx, true});
}

struct BoxMomentum {
  double x = 0.0, y = 0.0, scale = 0.0;  // sum m v, and sum m |v| (what round-off is measured against)
};
BoxMomentum box_momentum(const sph::Particles& p) {
  BoxMomentum b;
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.x += p.m[i] * p.vx[i];
    b.y += p.m[i] * p.vy[i];
    b.scale += p.m[i] * std::hypot(p.vx[i], p.vy[i]);
  }
  return b;
}

// The box's run: its momentum drift at each sample.
struct BoxRun {
  std::vector<double> steps, momentum_drift;
  double wall_time = 0.0, particles = 0.0;
};

const CheckDefinition volume_drift_check{
    "volume_drift", "max over the samples of |sum m/rho / (sum m/rho)(0) - 1| of the fluid", "", BoundKind::at_most,
    "1e-2", "1e-2", "the fluid's volume at the start",
    "a weakly compressible fluid's density deviates from rho0 by about Ma^2 = 1e-2 at the scene's Mach number 0.1; "
    "a creeping volume would exceed it over a long run"};
const CheckDefinition cross_momentum_check{
    "cross_momentum", "max over the samples of |P_y| / |P_x(end)|", "", BoundKind::at_most, "1e-12", "1e-12",
    "zero: the flow between the plates has no momentum across them",
    "the walls and the pair forces are symmetric across the channel, so P_y is round-off (1e-14 over 1e6 steps)"};
const CheckDefinition box_momentum_check{
    "box_momentum", "max over the samples of |P - P(0)| / sum m |v|(0) in the doubly periodic box", "",
    BoundKind::at_most, "1e-13", "1e-13", "the box's momentum at the start (no walls, no force)",
    "the SPH pair forces are antisymmetric: momentum changes by round-off only, a few hundred machine epsilons"};
const CheckDefinition memory_growth_check{
    "memory_growth", "resident memory at the end minus after the first sample", "kB", BoundKind::at_most, "1024",
    "1024", "the process's resident memory after the first sample",
    "no allocation inside a time step: the memory after the first sample stays, up to the allocator's pages (1 MB)"};

class LongRunStudy : public Study {
 public:
  std::string name() const override { return "long-run"; }
  std::string summary() const override {
    return "a million steps of the Poiseuille start-up: volume and momentum drift, error and memory over "
           "the run (a benchmark of reliability)";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_integer("steps", quick ? "20000" : "1000000", "time steps to take", 100, 1000000000);
    p.declare_integer("samples", quick ? "20" : "100", "samples of the conserved quantities over the run", 2, 100000);
    p.declare_integer("resolution", "20", "particles across the plates", 4, 100000);
    declare_startup_scene_parameters(p, StartupFlowKind::poiseuille);
    declare_check(p, steady_error_check(), quick);
    for (const CheckDefinition* d : {&volume_drift_check, &cross_momentum_check, &box_momentum_check,
                                     &memory_growth_check})
      declare_check(p, *d, quick);
  }

  // The error of the steady flow at the end, against the series, bound as the start-up's.
  static CheckDefinition steady_error_check() {
    return startup_checks("the series solution (Morris, Fox & Zhu 1997, section 4.2) at the end time", 20, 20)
        .l2_developed;
  }

  void validate(const ParameterSet& p) const override {
    if (p.integer("samples") > p.integer("steps"))
      throw InputError("parameter 'samples' = " + std::to_string(p.integer("samples")) +
                       " is more than 'steps' = " + std::to_string(p.integer("steps")) + "; allowed: samples <= steps");
    try {
      StartupScene scene = make_startup_scene(StartupFlowKind::poiseuille, int(p.integer("resolution")), p);
      const sph::Simulation probe(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    StartupScene scene = make_startup_scene(StartupFlowKind::poiseuille, int(p.integer("resolution")), p);
    // The step of the stability bounds, fixed, so that the run takes exactly `steps` steps (the
    // bound is the viscous one, the same at every step).
    {
      const sph::Simulation probe(scene.fill.particles, scene.physics, scene.fill.domain);
      if (scene.physics.forced_time_step <= 0.0) scene.physics.forced_time_step = probe.next_time_step();
    }
    sph::Simulation simulation(scene.fill.particles, scene.physics, scene.fill.domain);
    const double dt = scene.physics.forced_time_step;
    const long steps = p.integer("steps"), samples = p.integer("samples");
    const double particles = double(simulation.particles().size());
    Progress progress(particles * double(steps), name());

    std::vector<Sample> series = {sample(simulation, scene)};
    double wall_time = 0.0;
    for (long k = 1; k <= samples; ++k) {
      const long target = steps * k / samples;
      const auto start = std::chrono::steady_clock::now();
      simulation.advance_to(double(target) * dt, [&](const sph::Simulation&) { progress.advance(particles, name()); });
      wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      series.push_back(sample(simulation, scene));
    }
    progress.finish();

    // The series' steady momentum: sum over the fluid of m u_steady(y).
    const sph::Particles& q = simulation.particles();
    double steady_momentum = 0.0;
    {
      const double lower = scene.channel.lower_wall(0.0);
      std::vector<double> y, m;
      for (std::size_t i = 0; i < q.size(); ++i)
        if (!sph::is_wall(q.kind[i])) {
          y.push_back(q.y[i] - lower);
          m.push_back(q.m[i]);
        }
      const std::vector<double> u = scene.exact->velocity(y, 1e30);  // t -> infinity: the steady profile
      for (std::size_t k = 0; k < u.size(); ++k) steady_momentum += m[k] * u[k];
    }

    // The periodic box: the same number of steps, its momentum sampled as often.
    sph::Simulation box = periodic_box();
    const double box_dt = box.next_time_step();
    const BoxMomentum box_start = box_momentum(box.particles());
    BoxRun box_run{{0.0}, {0.0}, 0.0, double(box.particles().size())};
    const auto box_begin = std::chrono::steady_clock::now();
    for (long k = 1; k <= samples; ++k) {
      box.advance_to(double(steps * k / samples) * box_dt);
      const BoxMomentum m = box_momentum(box.particles());
      box_run.steps.push_back(double(box.steps()));
      box_run.momentum_drift.push_back(std::hypot(m.x - box_start.x, m.y - box_start.y) / box_start.scale);
    }
    box_run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - box_begin).count();
    return write_results(out, p, context, series, wall_time, particles, steady_momentum, dt, box_run);
  }

 private:
  std::vector<Check> write_results(const OutputDirectory& out, const ParameterSet& p, const RunContext& context,
                                   const std::vector<Sample>& series, double wall_time, double particles,
                                   double steady_momentum, double dt, const BoxRun& box) const {
    const Sample &first = series.front(), &last = series.back();
    // The second half of the run is steady: the momentum's drift over it.
    const Sample& middle = series[series.size() / 2];
    double volume_drift = 0.0, cross_momentum = 0.0, steady_drift = 0.0;
    for (const Sample& s : series) {
      volume_drift = std::max(volume_drift, std::abs(s.volume / first.volume - 1.0));
      cross_momentum = std::max(cross_momentum, std::abs(s.momentum_y) / std::abs(last.momentum_x));
      if (s.steps >= middle.steps) steady_drift = std::max(steady_drift, std::abs(s.momentum_x / middle.momentum_x - 1.0));
    }
    double resident_peak = 0.0;
    for (const Sample& s : series) resident_peak = std::max(resident_peak, s.resident_kb);
    const Sample& after_first = series[1];  // the first sample after stepping began
    const double growth_kb = last.resident_kb - after_first.resident_kb;

    double box_drift = 0.0;
    for (double d : box.momentum_drift) box_drift = std::max(box_drift, d);
    Verdict verdict(p, name());
    verdict.add(steady_error_check(), "n = " + std::to_string(p.integer("resolution")) + ", end", last.l2);
    verdict.add(volume_drift_check, "", volume_drift);
    verdict.add(cross_momentum_check, "", cross_momentum);
    verdict.add(box_momentum_check, "", box_drift);
    verdict.add(memory_growth_check, "", growth_kb);
    const std::vector<Check> checks = verdict.checks();

    Hdf5File h5 = results_file(out, *this, p, context);
    auto column = [&](auto field) {
      std::vector<double> v;
      for (const Sample& s : series) v.push_back(double(field(s)));
      return v;
    };
    h5.write("poiseuille", "steps", column([](const Sample& s) { return s.steps; }));
    h5.write("poiseuille", "time", column([](const Sample& s) { return s.time; }));
    h5.write("poiseuille", "volume", column([](const Sample& s) { return s.volume; }));
    h5.write("poiseuille", "momentum_x", column([](const Sample& s) { return s.momentum_x; }));
    h5.write("poiseuille", "momentum_y", column([](const Sample& s) { return s.momentum_y; }));
    h5.write("poiseuille", "L2", column([](const Sample& s) { return s.l2; }));
    h5.write("poiseuille", "resident_kB", column([](const Sample& s) { return s.resident_kb; }));
    h5.attribute("poiseuille", "steady_momentum", steady_momentum);
    write_checks(h5, checks);
    h5.close();
    Hdf5File box_h5(out.file("box.h5"));
    box_h5.write("box", "steps", box.steps);
    box_h5.write("box", "momentum_drift", box.momentum_drift);
    box_h5.close();

    nlohmann::json j = summary_head(*this, p, context);
    j["reference"] = "the Poiseuille start-up series (docs/physics.md section 2) and its steady state";
    j["particles"] = particles;
    j["steps"] = last.steps;
    j["time_step_s"] = dt;
    j["end_time_s"] = last.time;
    j["wall_time_s"] = wall_time;
    j["ns_per_particle_step"] = 1e9 * wall_time / (particles * double(last.steps));
    j["volume_drift"] = volume_drift;
    j["momentum_drift_second_half"] = steady_drift;
    j["momentum_against_steady_series"] = last.momentum_x / steady_momentum - 1.0;
    j["cross_momentum_over_momentum"] = cross_momentum;
    j["L2_end"] = last.l2;
    j["resident_kB_after_first_sample"] = after_first.resident_kb;
    j["resident_kB_end"] = last.resident_kb;
    j["resident_kB_peak"] = resident_peak;
    j["resident_growth_kB"] = growth_kb;
    j["definitions"] = {
        {"volume_drift", "max over samples |sum m/rho / (sum m/rho)(0) - 1| (fluid)"},
        {"momentum_drift_second_half", "max over the samples of the second half |P_x / P_x(middle) - 1|"},
        {"momentum_against_steady_series", "P_x(end) / sum m u_steady(y) - 1"},
        {"cross_momentum_over_momentum", "max over samples |P_y| / |P_x(end)|"},
        {"resident_growth_kB", "resident memory at the end minus after the first sample"}};
    j["box"] = {{"particles", box.particles},
                {"steps", box.steps.back()},
                {"wall_time_s", box.wall_time},
                {"momentum_drift", box_drift},
                {"definition", "max over samples |P(t) - P(0)| / sum m |v|(0): a doubly periodic box, no walls, "
                               "no force"}};
    j["checks"] = checks_json(checks);
    out.write_text("summary.json", j.dump(2) + "\n");
    write_checks(out, checks);

    Table table({"quantity", "value"});
    table.add_row({"steps", std::to_string(last.steps)});
    table.add_row({"particles", std::to_string(long(particles))});
    table.add_row({"wall time [s]", Table::fixed(wall_time, 1)});
    table.add_row({"ns per particle-step", Table::fixed(j["ns_per_particle_step"].get<double>(), 1)});
    table.add_row({"max |volume drift|", Table::scientific(volume_drift, 2)});
    table.add_row({"momentum drift, second half", Table::scientific(steady_drift, 2)});
    table.add_row({"momentum vs steady series", Table::scientific(j["momentum_against_steady_series"].get<double>(), 2)});
    table.add_row({"max |P_y| / P_x", Table::scientific(cross_momentum, 2)});
    table.add_row({"L2 / U_ref at the end", Table::scientific(last.l2, 2)});
    table.add_row({"resident memory after first sample [kB]", Table::fixed(after_first.resident_kb, 0)});
    table.add_row({"resident memory growth [kB]", Table::fixed(growth_kb, 0)});
    out.write_table("long_run", table, "long-run: conserved quantities and memory over the run");
    std::cout << table.text() << "\nperiodic box (" << long(box.particles) << " particles, " << long(box.steps.back())
              << " steps, " << Table::fixed(box.wall_time, 1) << " s): max |P - P(0)| / sum m|v| = "
              << Table::scientific(box_drift, 2) << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, box.h5, tables/\n";
    return checks;
  }
};

}  // namespace

std::unique_ptr<Study> make_long_run_study() { return std::make_unique<LongRunStudy>(); }

}  // namespace studies
