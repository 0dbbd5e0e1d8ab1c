// Studies `couette-convergence` and `poiseuille-convergence` (thesis section 4.1;
// docs/physics.md section 2, error protocol): the startup flows at a ladder of resolutions, every fluid
// particle's velocity compared with the series solution at the comparison times; L2 and Linf
// errors relative to U_ref, observed orders, and the cost of every run.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "coupling/error_norms.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "studies/harness/rank_sweep.h"
#include "sph/simulation.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/harness/vtk_snapshot.h"

namespace studies {

namespace {

const std::string series_reference = "the series solution (Morris, Fox & Zhu 1997, sections 4.1-4.2)";
// The ladders of the full and the quick variant; their finest resolutions state the checks' bounds.
const char* const full_ladder = "10,20,40,80";
const char* const quick_ladder = "10,20";
constexpr int full_finest = 80, quick_finest = 20;

struct RunResult {
  int resolution = 0;
  std::size_t particles = 0, fluid_particles = 0;
  double spacing = 0.0, smoothing_length = 0.0, time_step = 0.0;
  double lattice_number = 0.0;          // Re l / dx
  std::string equation_of_state;        // as chosen at that lattice number
  std::uint64_t steps = 0, pair_interactions = 0;
  std::uint64_t viscous_solves = 0, viscous_iterations = 0;  // implicit viscosity
  std::uint64_t advection_steps = 0;  // dual time stepping: the steps that evaluated viscosity
  double wall_time = 0.0;
  std::vector<ComparisonAtTime> comparisons;
};

class StartupConvergenceStudy : public Study {
 public:
  explicit StartupConvergenceStudy(StartupFlowKind kind) : kind_(kind) {}

  std::string name() const override { return to_string(kind_) + "-convergence"; }
  std::string plot_script() const override { return "plot_startup_convergence.py"; }

  std::string summary() const override {
    return kind_ == StartupFlowKind::poiseuille
               ? "startup Poiseuille flow at 10-80 particles across vs the series solution: L2/Linf errors, orders, cost"
               : "startup Couette flow at 10-80 particles across vs the series solution: L2/Linf errors, orders, cost";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_integer_list("resolutions", quick ? quick_ladder : full_ladder,
                           "particles across the channel, one run each", 4, 100000);
    p.declare_real_list("times", quick ? "0.0225,0.225" : "0.0225,0.045,0.1125,0.225,1.0", "s",
                        "comparison times; the run ends at the last", 0.0, false);
    p.declare_flag("snapshots", true, "write a VTK particle snapshot at every comparison time");
    declare_startup_scene_parameters(p, kind_);
    declare_startup_checks(p, startup_checks(series_reference, full_finest, quick_finest), quick);
  }

  void validate(const ParameterSet& p) const override {
    for (long n : p.integer_list("resolutions")) {
      try {
        StartupScene scene = make_startup_scene(kind_, static_cast<int>(n), p);
        sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string(e.what()) + " (at " + std::to_string(n) + " particles across)");
      }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    const std::vector<long> resolutions = p.integer_list("resolutions");
    const std::vector<double> times = p.real_list("times");
    const bool snapshots = p.flag("snapshots");
    OutputDirectory out(context.output_directory);

    // Every run's scene and simulation, set up once: their time steps size the progress bar.
    struct Run {
      StartupScene scene;
      std::unique_ptr<sph::Simulation> simulation;
      std::size_t particles = 0, fluid_particles = 0;
      double first_time_step = 0.0;
    };
    std::vector<Run> setups;
    std::vector<double> work;  // particle-steps of each run
    for (long n : resolutions) {
      StartupScene scene = make_startup_scene(kind_, static_cast<int>(n), p);
      auto simulation =
          std::make_unique<sph::Simulation>(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
      work.push_back(double(simulation->particles().size()) * std::ceil(times.back() / simulation->next_time_step()));
      const std::size_t particles = simulation->particles().size();
      const std::size_t fluid = simulation->particles().count(sph::Kind::fluid);
      const double first_step = simulation->next_time_step();
      setups.push_back({std::move(scene), std::move(simulation), particles, fluid, first_step});
    }
    // The resolutions are independent runs: over MPI ranks, each rank runs its share.
    const RankSweep sweep(work, context);
    Progress progress(sweep.my_work(), progress_label(name(), context), context.rank == 0);

    Checkpoints checkpoints(out, context.checkpoints);
    const std::string scene_name = to_string(kind_);
    auto tag_of = [&](long resolution) { return scene_name + "_" + resolution_tag(resolution); };
    // One run, to its record: the comparisons, the wall time and the counters.
    auto run_one = [&](std::size_t index) {
      const StartupScene& scene = setups[index].scene;
      sph::Simulation& simulation = *setups[index].simulation;
      std::vector<ComparisonAtTime> comparisons;
      double wall_time = 0.0;
      const std::string tag = tag_of(scene.fill.particles_across);
      const std::string what = scene_name + " " + std::to_string(scene.fill.particles_across) + " across";
      auto record = [&](double wall) {
        RunRecord r;
        add_to_record(r, comparisons);
        r.numbers["wall_time"] = wall;
        return r;
      };
      // A restart continues the run from its checkpoint, with the comparisons made before it.
      RunRecord restored_record;
      const auto restored = checkpoints.restore(tag, simulation, restored_record);
      if (restored != Checkpoints::Restored::nothing) {
        comparisons = comparisons_from_record(restored_record, scene);
        wall_time = restored_record.number("wall_time");
        progress.advance(double(simulation.particles().size()) * double(simulation.steps()), what);
      }
      std::optional<PvdCollection> pvd;
      if (snapshots) {
        pvd.emplace(out.file("vtk/" + tag + ".pvd"));  // the state at rest, so that ParaView shows the start of the run too
        if (restored == Checkpoints::Restored::nothing)
          write_particle_snapshot(out.file("vtk/" + tag + "_initial.vtp"), simulation.particles(), 0.0);
        pvd->add(0.0, tag + "_initial.vtp");
        for (std::size_t k = 0; k < comparisons.size(); ++k)
          pvd->add(comparisons[k].time, tag + "_t" + std::to_string(k) + ".vtp");
      }
      for (std::size_t k = comparisons.size(); k < times.size(); ++k) {
        const auto start = std::chrono::steady_clock::now();
        auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        try {
          simulation.advance_to(times[k], [&](const sph::Simulation& s) {
            progress.advance(double(s.particles().size()), what);
            checkpoints.after_step(tag, s, [&] { return record(wall_time + elapsed()); });
          });
        } catch (const sph::InstabilityError&) {  // the failing state, for a look in ParaView
          if (snapshots) {
            write_particle_snapshot(out.file("vtk/" + tag + "_unstable.vtp"), simulation.particles(), simulation.time());
            pvd->add(simulation.time(), tag + "_unstable.vtp");
          }
          throw;
        }
        wall_time += elapsed();
        comparisons.push_back(compare_with_series(simulation, scene));
        if (snapshots) {
          const std::string file = "vtk/" + tag + "_t" + std::to_string(k) + ".vtp";
          write_particle_snapshot(out.file(file), simulation.particles(), simulation.time());
          pvd->add(simulation.time(), tag + "_t" + std::to_string(k) + ".vtp");
        }
      }
      if (restored != Checkpoints::Restored::finished) checkpoints.finish(tag, simulation, record(wall_time));
      RunRecord r = record(wall_time);
      r.numbers["steps"] = double(simulation.steps());
      r.numbers["pair_interactions"] = double(simulation.pair_interactions());
      r.numbers["viscous_solves"] = double(simulation.viscous_solves());
      r.numbers["viscous_iterations"] = double(simulation.viscous_iterations());
      r.numbers["advection_steps"] = double(simulation.advection_steps());
      return to_json(r);
    };
    const std::vector<nlohmann::json> records = sweep.run(run_one);
    progress.finish();
    if (context.rank != 0) return {};  // rank 0 writes what collects the runs

    std::vector<RunResult> runs;
    Hdf5File h5 = results_file(out, *this, p, context);
    for (std::size_t index = 0; index < setups.size(); ++index) {
      const StartupScene& scene = setups[index].scene;
      const RunRecord r = record_from_json(records[index]);
      RunResult run;
      run.resolution = scene.fill.particles_across;
      run.particles = setups[index].particles;
      run.fluid_particles = setups[index].fluid_particles;
      run.spacing = scene.fill.spacing_y;
      run.smoothing_length = scene.physics.smoothing_length;
      run.lattice_number = scene.lattice_number;
      run.equation_of_state = sph::to_string(scene.physics.equation_of_state);
      run.time_step = setups[index].first_time_step;
      run.comparisons = comparisons_from_record(r, scene);
      run.wall_time = r.number("wall_time");
      run.steps = std::uint64_t(r.number("steps"));
      run.pair_interactions = std::uint64_t(r.number("pair_interactions"));
      run.viscous_solves = std::uint64_t(r.number("viscous_solves"));
      run.viscous_iterations = std::uint64_t(r.number("viscous_iterations"));
      run.advection_steps = std::uint64_t(r.number("advection_steps"));
      write_run_to_hdf5(h5, scene_name, run);
      runs.push_back(std::move(run));
    }
    const double viscous_time = std::pow(p.real("channel_width"), 2) / p.real("kinematic_viscosity");
    const std::vector<Check> checks = check_runs(p, runs, viscous_time);
    write_checks(h5, checks);
    h5.close();

    const reference_fem::StartupFlow& exact = *setups.front().scene.exact;  // the same at every resolution
    nlohmann::json summary = make_summary(p, context, runs, exact.reference_velocity(), exact.description());
    summary["checks"] = checks_json(checks);
    write_tables(out, runs);
    write_checks(out, checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    std::cout << convergence_table(runs).text() << "\n" << cost_table(runs).text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/"
              << (snapshots ? ", vtk/ (open vtk/*.pvd in ParaView)" : "") << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the resolutions over the ranks

 private:
  std::vector<Check> check_runs(const ParameterSet& p, const std::vector<RunResult>& runs,
                                double viscous_time) const {
    Verdict verdict(p, name());
    std::vector<StartupRung> ladder;
    for (const RunResult& run : runs) ladder.push_back({run.resolution, &run.comparisons});
    check_startup_ladder(verdict, startup_checks(series_reference, full_finest, quick_finest), "", ladder, viscous_time, true);
    return verdict.checks();
  }

  static void write_run_to_hdf5(Hdf5File& h5, const std::string& scene, const RunResult& run) {
    const std::string group = scene + "/" + resolution_tag(run.resolution);
    h5.attribute(group, "particles_across", double(run.resolution));
    h5.attribute(group, "spacing_m", run.spacing);
    h5.attribute(group, "smoothing_length_m", run.smoothing_length);
    h5.attribute(group, "lattice_number", run.lattice_number);
    h5.attribute(group, "equation_of_state", run.equation_of_state);
    write_comparisons(h5, group, run.comparisons, "u_exact");
  }

  nlohmann::json make_summary(const ParameterSet& p, const RunContext& context, const std::vector<RunResult>& runs,
                              double reference_velocity, const std::string& reference) const {
    nlohmann::json j = summary_head(*this, p, context);
    j["reference"] = reference;
    j["reference_velocity_m_per_s"] = reference_velocity;
    j["error_definition"] = "L2 = sqrt(mean over fluid particles of (u - u_exact)^2) / U_ref; "
                            "Linf = max |u - u_exact| / U_ref";
    for (const auto& run : runs) {
      nlohmann::json r;
      r["scene"] = to_string(kind_);
      r["resolution"] = run.resolution;
      r["particles"] = run.particles;
      r["fluid_particles"] = run.fluid_particles;
      r["spacing_m"] = run.spacing;
      r["smoothing_length_m"] = run.smoothing_length;
      r["lattice_number"] = run.lattice_number;
      r["equation_of_state"] = run.equation_of_state;
      r["time_step_s"] = run.time_step;
      r["steps"] = run.steps;
      r["wall_time_s"] = run.wall_time;
      r["pair_interactions"] = run.pair_interactions;
      r["pair_interactions_per_s"] = double(run.pair_interactions) / run.wall_time;
      r["particle_steps_per_s"] = double(run.particles) * double(run.steps) / run.wall_time;
      r["viscous_solves"] = run.viscous_solves;
      r["viscous_iterations"] = run.viscous_iterations;
      r["advection_steps"] = run.advection_steps;
      for (const auto& c : run.comparisons)
        r["errors"].push_back({{"time", c.time}, {"L2", c.errors.l2}, {"Linf", c.errors.linf}});
      j["runs"].push_back(r);
    }
    j["observed_orders"] = nlohmann::json::array();
    for (std::size_t k = 1; k < runs.size(); ++k)
      for (std::size_t t = 0; t < runs[k].comparisons.size(); ++t) {
        const auto& coarse = runs[k - 1].comparisons[t].errors;
        const auto& fine = runs[k].comparisons[t].errors;
        const double n0 = runs[k - 1].resolution, n1 = runs[k].resolution;
        j["observed_orders"].push_back({{"time", runs[k].comparisons[t].time},
                                        {"resolutions", {runs[k - 1].resolution, runs[k].resolution}},
                                        {"L2", coupling::observed_order(coarse.l2, fine.l2, n0, n1)},
                                        {"Linf", coupling::observed_order(coarse.linf, fine.linf, n0, n1)}});
      }
    j["units"] = {{"time", "s"}, {"L2", "1 (relative to U_ref)"}, {"Linf", "1 (relative to U_ref)"},
                  {"wall_time_s", "s"}, {"spacing_m", "m"}};
    return j;
  }

  static Table convergence_table(const std::vector<RunResult>& runs) {
    Table table({"n across", "t [s]", "L2/U_ref", "L2 order", "Linf/U_ref", "Linf order"});
    for (std::size_t k = 0; k < runs.size(); ++k)
      for (std::size_t t = 0; t < runs[k].comparisons.size(); ++t) {
        const auto& e = runs[k].comparisons[t].errors;
        std::string l2_order = "-", linf_order = "-";
        if (k > 0) {
          const auto& c = runs[k - 1].comparisons[t].errors;
          const double n0 = runs[k - 1].resolution, n1 = runs[k].resolution;
          l2_order = Table::fixed(coupling::observed_order(c.l2, e.l2, n0, n1));
          linf_order = Table::fixed(coupling::observed_order(c.linf, e.linf, n0, n1));
        }
        table.add_row({std::to_string(runs[k].resolution), Table::fixed(runs[k].comparisons[t].time, 4),
                       Table::scientific(e.l2), l2_order, Table::scientific(e.linf), linf_order});
      }
    return table;
  }

  static Table cost_table(const std::vector<RunResult>& runs) {
    Table table({"n across", "particles", "steps", "wall time [s]", "pair interactions/s", "particle-steps/s"});
    for (const auto& run : runs)
      table.add_row({std::to_string(run.resolution), std::to_string(run.particles), std::to_string(run.steps),
                     Table::fixed(run.wall_time, 2),
                     Table::scientific(double(run.pair_interactions) / run.wall_time, 2),
                     Table::scientific(double(run.particles) * double(run.steps) / run.wall_time, 2)});
    return table;
  }

  void write_tables(const OutputDirectory& out, const std::vector<RunResult>& runs) const {
    const Table convergence = convergence_table(runs), cost = cost_table(runs);
    out.write_table("convergence", convergence, name() + ": errors against the series solution, relative to U_ref");
    out.write_table("cost", cost, name() + ": cost of each run");
  }

  StartupFlowKind kind_;
};

}  // namespace

std::unique_ptr<Study> make_couette_convergence_study() {
  return std::make_unique<StartupConvergenceStudy>(StartupFlowKind::couette);
}

std::unique_ptr<Study> make_poiseuille_convergence_study() {
  return std::make_unique<StartupConvergenceStudy>(StartupFlowKind::poiseuille);
}

}  // namespace studies
