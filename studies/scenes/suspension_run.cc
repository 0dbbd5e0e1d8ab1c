#include "studies/scenes/suspension_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "studies/harness/input_error.h"
#include "studies/harness/rank_sweep.h"
#include "studies/harness/vtk_snapshot.h"
#include "studies/scenes/cell_run.h"

namespace studies {

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

// The diagnostics' fields by name: one list for results.h5, a checkpoint's record and back.
using Field = std::pair<const char*, double SuspensionDiagnostics::*>;
const std::vector<Field>& diagnostic_fields() {
  static const std::vector<Field> fields = {
      {"time", &SuspensionDiagnostics::time},
      {"flow_rate", &SuspensionDiagnostics::flow_rate},
      {"relative_viscosity", &SuspensionDiagnostics::relative_viscosity},
      {"tube_hematocrit", &SuspensionDiagnostics::tube_hematocrit},
      {"discharge_hematocrit", &SuspensionDiagnostics::discharge_hematocrit},
      {"cell_free_layer_lower", &SuspensionDiagnostics::cell_free_layer_lower},
      {"cell_free_layer_upper", &SuspensionDiagnostics::cell_free_layer_upper},
      {"cell_free_layer", &SuspensionDiagnostics::cell_free_layer},
      {"max_area_drift", &SuspensionDiagnostics::max_area_drift},
      {"max_perimeter_drift", &SuspensionDiagnostics::max_perimeter_drift}};
  return fields;
}
using Count = std::pair<const char*, std::size_t SuspensionDiagnostics::*>;
const std::vector<Count>& diagnostic_counts() {
  static const std::vector<Count> counts = {{"leaked", &SuspensionDiagnostics::leaked},
                                            {"self_crossings", &SuspensionDiagnostics::self_crossings}};
  return counts;
}

void add_diagnostics(RunRecord& record, const std::string& name, const std::vector<SuspensionDiagnostics>& series) {
  for (const auto& [field, member] : diagnostic_fields()) {
    std::vector<double>& values = record.arrays[name + "_" + field];
    for (const SuspensionDiagnostics& d : series) values.push_back(d.*member);
  }
  for (const auto& [field, member] : diagnostic_counts()) {
    std::vector<double>& values = record.arrays[name + "_" + field];
    for (const SuspensionDiagnostics& d : series) values.push_back(double(d.*member));
  }
}

std::vector<SuspensionDiagnostics> diagnostics_from(const RunRecord& record, const std::string& name) {
  std::vector<SuspensionDiagnostics> series(record.array(name + "_time").size());
  for (const auto& [field, member] : diagnostic_fields()) {
    const std::vector<double>& values = record.array(name + "_" + field);
    for (std::size_t k = 0; k < series.size(); ++k) series[k].*member = values.at(k);
  }
  for (const auto& [field, member] : diagnostic_counts()) {
    const std::vector<double>& values = record.array(name + "_" + field);
    for (std::size_t k = 0; k < series.size(); ++k) series[k].*member = static_cast<std::size_t>(values.at(k));
  }
  return series;
}

SuspensionRunResult describe_suspension_run(const SuspensionScene& scene, const std::string& tag) {
  SuspensionRunResult run;
  run.tag = tag;
  run.set = scene.set;
  run.width = scene.channel.narrowest_width();
  run.period = scene.channel.period;
  run.lower_wall = scene.channel.centre_y - 0.5 * run.width;
  run.hematocrit = scene.placement.hematocrit;
  run.cells = scene.membranes.size();
  run.plasma_velocity = scene.plasma_velocity;
  run.plasma_flow_rate = scene.plasma_flow_rate;
  return run;
}

// What a run has recorded so far, and back; a finished run's record holds its cost too.
RunRecord suspension_run_record(const SuspensionRunResult& run, double wall_time) {
  RunRecord r;
  add_diagnostics(r, "history", run.history);
  r.numbers["wall_time"] = wall_time;
  return r;
}

RunRecord finished_suspension_run_record(const SuspensionRunResult& run) {
  RunRecord r = suspension_run_record(run, run.wall_time);
  r.numbers["particles"] = double(run.particles);
  r.numbers["membrane_particles"] = double(run.membrane_particles);
  r.numbers["first_time_step"] = run.first_time_step;
  r.numbers["steps"] = double(run.steps);
  r.numbers["pair_interactions"] = double(run.pair_interactions);
  for (std::size_t c = 0; c < run.final_contours.size(); ++c) {
    r.arrays["contour" + std::to_string(c) + "_x"] = run.final_contours[c].x;
    r.arrays["contour" + std::to_string(c) + "_y"] = run.final_contours[c].y;
  }
  return r;
}

// The run's extremes from its time series.
void summarise(SuspensionRunResult& run) {
  run.max_area_drift = run.max_perimeter_drift = 0.0;
  run.max_leaked = run.self_crossings = 0;
  for (const SuspensionDiagnostics& d : run.history) {
    run.max_area_drift = std::max(run.max_area_drift, d.max_area_drift);
    run.max_perimeter_drift = std::max(run.max_perimeter_drift, d.max_perimeter_drift);
    run.max_leaked = std::max(run.max_leaked, d.leaked);
    run.self_crossings += d.self_crossings > 0;
  }
}

SuspensionRunResult suspension_run_from_record(const RunRecord& r, SuspensionRunResult run) {
  run.history = diagnostics_from(r, "history");
  run.wall_time = r.number("wall_time");
  run.particles = static_cast<std::size_t>(r.number("particles"));
  run.membrane_particles = static_cast<std::size_t>(r.number("membrane_particles"));
  run.first_time_step = r.number("first_time_step");
  run.steps = static_cast<std::uint64_t>(r.number("steps"));
  run.pair_interactions = static_cast<std::uint64_t>(r.number("pair_interactions"));
  run.final_contours.resize(run.cells);
  for (std::size_t c = 0; c < run.cells; ++c) {
    run.final_contours[c].x = r.array("contour" + std::to_string(c) + "_x");
    run.final_contours[c].y = r.array("contour" + std::to_string(c) + "_y");
  }
  summarise(run);
  return run;
}

// Every membrane with its particles' velocities and ids.
std::vector<MembraneSnapshot> membrane_snapshots(const sph::Simulation& simulation) {
  std::vector<MembraneSnapshot> membranes;
  const sph::Particles& particles = simulation.particles();
  for (std::size_t c = 0; c < simulation.cells(); ++c) {
    MembraneSnapshot m{simulation.membrane_contour(c), {}, simulation.membrane(c).rest_length, {}};
    for (std::uint32_t i : simulation.membrane_ring(c)) {
      m.velocity.push_back({particles.vx[i], particles.vy[i]});
      m.id.push_back(long(particles.id[i]));
    }
    membranes.push_back(std::move(m));
  }
  return membranes;
}

}  // namespace

SuspensionRunOptions suspension_run_options(const ParameterSet& p, const std::string& tag) {
  const CellRunOptions cell = cell_run_options(p, tag);
  SuspensionRunOptions o;
  o.end_time = cell.end_time;
  o.snapshot_times = cell.snapshot_times;
  o.diagnostics_interval = cell.diagnostics_interval;
  o.snapshots = cell.snapshots;
  o.tag = tag;
  return o;
}

double estimated_work(const SuspensionScene& scene, double end_time, const std::string& where) {
  try {
    const sph::Simulation probe(scene.fill.particles, scene.physics, scene.fill.domain, scene.membranes);
    return double(probe.particles().size()) * std::ceil(end_time / probe.next_time_step());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string(e.what()) + " (" + where + ")");
  }
}

SuspensionRunResult run_suspension_scene(SuspensionScene scene, const SuspensionRunOptions& options,
                                         const OutputDirectory& out, Progress& progress) {
  SuspensionRunResult run = describe_suspension_run(scene, options.tag);
  sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain, scene.membranes);
  run.particles = simulation.particles().size();
  for (std::size_t c = 0; c < simulation.cells(); ++c) run.membrane_particles += simulation.membrane(c).size();
  run.first_time_step = simulation.next_time_step();

  const std::vector<double> stops = cell_run_stops(options.end_time, options.diagnostics_interval, options.snapshot_times);
  const double interval = options.diagnostics_interval;
  PvdCollection particles_pvd(out.file("vtk/" + options.tag + ".pvd")),
      membrane_pvd(out.file("vtk/" + options.tag + "_membranes.pvd"));
  auto snapshot_stem = [&](std::size_t k) { return options.tag + "_t" + std::to_string(k); };
  auto write_snapshot = [&](const std::string& stem) {
    write_particle_snapshot(out.file("vtk/" + stem + ".vtp"), simulation.particles(), simulation.time());
    write_membrane_snapshot(out.file("vtk/" + stem + "_membranes.vtp"), membrane_snapshots(simulation), simulation.time());
    particles_pvd.add(simulation.time(), stem + ".vtp");
    membrane_pvd.add(simulation.time(), stem + "_membranes.vtp");
  };
  auto is_snapshot = [&](double t) {
    return std::any_of(options.snapshot_times.begin(), options.snapshot_times.end(),
                       [&](double s) { return std::abs(s - t) <= 1e-12 * options.end_time; });
  };

  RunRecord restored_record;
  const auto restored = options.checkpoints ? options.checkpoints->restore(options.tag, simulation, restored_record)
                                            : Checkpoints::Restored::nothing;
  std::size_t snapshot = 0;
  if (restored == Checkpoints::Restored::nothing) {
    run.history.push_back(diagnose_suspension(simulation, scene));
    if (options.snapshots) write_snapshot(options.tag + "_initial");
  } else {
    run.history = diagnostics_from(restored_record, "history");
    run.wall_time = restored_record.number("wall_time");
    progress.advance(double(simulation.particles().size()) * double(simulation.steps()), options.tag);
    if (options.snapshots) {  // the collections of the snapshots written before the stop
      particles_pvd.add(0.0, options.tag + "_initial.vtp");
      membrane_pvd.add(0.0, options.tag + "_initial_membranes.vtp");
    }
    for (double t : options.snapshot_times)
      if (t < simulation.time()) {
        if (options.snapshots) {
          particles_pvd.add(t, snapshot_stem(snapshot) + ".vtp");
          membrane_pvd.add(t, snapshot_stem(snapshot) + "_membranes.vtp");
        }
        ++snapshot;
      }
  }
  const double wall_time_before = run.wall_time;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  try {
    for (double stop : stops) {
      if (restored == Checkpoints::Restored::finished) break;
      // Stops before the checkpoint's time were recorded before it.
      if (stop < simulation.time()) continue;
      simulation.advance_to(stop, [&](const sph::Simulation& s) {
        progress.advance(double(s.particles().size()), options.tag);
        if (options.checkpoints)
          options.checkpoints->after_step(options.tag, s,
                                          [&] { return suspension_run_record(run, wall_time_before + elapsed()); });
      });
      progress.revise_run(simulation.time() / options.end_time);  // extrapolated from the mean step so far
      const bool on_interval = std::abs(stop / interval - std::round(stop / interval)) < 1e-9 ||
                               std::abs(stop - options.end_time) <= 1e-12 * options.end_time;
      if (on_interval) run.history.push_back(diagnose_suspension(simulation, scene));
      if (is_snapshot(stop)) {
        if (options.snapshots) write_snapshot(snapshot_stem(snapshot));
        ++snapshot;
      }
    }
  } catch (const sph::InstabilityError&) {
    write_particle_snapshot(out.file("vtk/" + options.tag + "_unstable.vtp"), simulation.particles(),
                            simulation.time());
    write_membrane_snapshot(out.file("vtk/" + options.tag + "_unstable_membranes.vtp"), membrane_snapshots(simulation),
                            simulation.time());
    throw;
  }
  if (restored != Checkpoints::Restored::finished) {
    run.wall_time = wall_time_before + elapsed();
    if (options.checkpoints) options.checkpoints->finish(options.tag, simulation, suspension_run_record(run, run.wall_time));
  }
  run.steps = simulation.steps();
  run.pair_interactions = simulation.pair_interactions();
  for (std::size_t c = 0; c < simulation.cells(); ++c) run.final_contours.push_back(simulation.membrane_contour(c));
  summarise(run);
  return run;
}

std::vector<SuspensionRunResult> run_suspension_scenes(std::vector<PlannedSuspensionRun> plan, Checkpoints& checkpoints,
                                                       const OutputDirectory& out, const RunContext& context,
                                                       const std::string& study) {
  std::vector<double> work;
  std::vector<SuspensionRunResult> described;
  for (const PlannedSuspensionRun& planned : plan) {
    work.push_back(planned.work);
    described.push_back(describe_suspension_run(planned.scene, planned.options.tag));
  }
  const RankSweep ranks(work, context);
  Progress progress(ranks.my_work(), progress_label(study, context), context.rank == 0);
  const std::vector<nlohmann::json> records = ranks.run([&](std::size_t k) {
    SuspensionRunOptions options = plan[k].options;
    options.checkpoints = &checkpoints;
    progress.begin_run(plan[k].work);
    const nlohmann::json record =
        to_json(finished_suspension_run_record(run_suspension_scene(std::move(plan[k].scene), options, out, progress)));
    progress.end_run();
    return record;
  });
  progress.finish();
  std::vector<SuspensionRunResult> runs;
  if (context.rank != 0) return runs;
  for (std::size_t k = 0; k < plan.size(); ++k)
    runs.push_back(suspension_run_from_record(record_from_json(records[k]), described[k]));
  return runs;
}

WindowAverage window_average(const std::vector<SuspensionDiagnostics>& history,
                             double (*quantity)(const SuspensionDiagnostics&), double span, int windows) {
  WindowAverage a;
  const double end = history.empty() ? 0.0 : history.back().time;
  a.start = end - span;
  if (history.empty() || windows < 1 || a.start < history.front().time - 1e-12 * span) {
    a.mean = a.spread = a.change = nan;
    return a;
  }
  const double length = span / windows;
  for (int w = 0; w < windows; ++w) {
    const double from = a.start + w * length, to = from + length;
    double sum = 0.0;
    int samples = 0;
    for (const SuspensionDiagnostics& d : history)
      if (d.time >= from - 1e-9 * length && d.time <= to + 1e-9 * length) {
        sum += quantity(d);
        ++samples;
      }
    a.window_means.push_back(samples > 0 ? sum / samples : nan);
  }
  double sum = 0.0;
  for (double m : a.window_means) sum += m;
  a.mean = sum / windows;
  const auto [lo, hi] = std::minmax_element(a.window_means.begin(), a.window_means.end());
  a.spread = (*hi - *lo) / std::abs(a.mean);
  a.change = (a.window_means.back() - a.window_means.front()) / std::abs(a.mean);
  return a;
}

void write_suspension_run(Hdf5File& h5, const SuspensionRunResult& run) {
  const std::string g = run.tag;
  h5.attribute(g, "parameter_set", run.set);
  h5.attribute(g, "width_m", run.width);
  h5.attribute(g, "period_m", run.period);
  h5.attribute(g, "lower_wall_m", run.lower_wall);
  h5.attribute(g, "hematocrit", run.hematocrit);
  h5.integer_attribute(g, "cells", long(run.cells));
  h5.attribute(g, "plasma_flow_rate_m2_per_s", run.plasma_flow_rate);
  for (const auto& [field, member] : diagnostic_fields()) {
    std::vector<double> values;
    for (const SuspensionDiagnostics& d : run.history) values.push_back(d.*member);
    h5.write(g + "/diagnostics", field, values);
  }
  for (const auto& [field, member] : diagnostic_counts()) {
    std::vector<long> values;
    for (const SuspensionDiagnostics& d : run.history) values.push_back(long(d.*member));
    h5.write(g + "/diagnostics", field, values);
  }
  for (std::size_t c = 0; c < run.final_contours.size(); ++c) {
    const std::string contour = g + "/final_contours/c" + std::to_string(c);
    h5.write(contour, "x", run.final_contours[c].x);
    h5.write(contour, "y", run.final_contours[c].y);
  }
  if (!run.history.empty()) h5.attribute(g + "/final_contours", "time_s", run.history.back().time);
}

nlohmann::json suspension_run_json(const SuspensionRunResult& run) {
  nlohmann::json j;
  j["tag"] = run.tag;
  j["parameter_set"] = run.set;
  j["width_m"] = run.width;
  j["period_m"] = run.period;
  j["hematocrit"] = run.hematocrit;
  j["cells"] = run.cells;
  j["plasma_velocity_m_per_s"] = run.plasma_velocity;
  j["plasma_flow_rate_m2_per_s"] = run.plasma_flow_rate;
  const SuspensionDiagnostics& end = run.history.back();
  j["final"] = {{"time_s", end.time},
                {"relative_viscosity", end.relative_viscosity},
                {"tube_hematocrit", end.tube_hematocrit},
                {"discharge_hematocrit", end.discharge_hematocrit},
                {"cell_free_layer_m", number_or_null(end.cell_free_layer)}};
  j["max_abs_area_drift"] = run.max_area_drift;
  j["max_abs_perimeter_drift"] = run.max_perimeter_drift;
  j["max_leaked_particles"] = run.max_leaked;
  j["membrane_self_crossings"] = run.self_crossings;
  j["particles"] = run.particles;
  j["membrane_particles"] = run.membrane_particles;
  j["steps"] = run.steps;
  j["first_time_step_s"] = run.first_time_step;
  j["wall_time_s"] = run.wall_time;
  j["pair_interactions"] = run.pair_interactions;
  j["particle_steps_per_s"] = double(run.particles) * double(run.steps) / run.wall_time;
  return j;
}

}  // namespace studies
