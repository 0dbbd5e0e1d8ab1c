#include "studies/scenes/cell_run.h"
#include "studies/harness/rank_sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "studies/harness/input_error.h"
#include "studies/harness/table.h"
#include "studies/harness/vtk_snapshot.h"

namespace studies {

double crossing_time(const std::vector<CellDiagnostics>& history, double CellDiagnostics::*field, double x) {
  for (std::size_t k = 1; k < history.size(); ++k)
    if (history[k - 1].*field < x && history[k].*field >= x) {
      const CellDiagnostics &a = history[k - 1], &b = history[k];
      return a.time + (x - a.*field) / (b.*field - a.*field) * (b.time - a.time);
    }
  return std::numeric_limits<double>::quiet_NaN();
}

double crossing_time(const std::vector<CellDiagnostics>& history, double x) {
  return crossing_time(history, &CellDiagnostics::centroid_x, x);
}

double estimated_work(const CellScene& scene, double end_time, const std::string& where) {
  try {
    const sph::Simulation probe(scene.fill.particles, scene.physics, scene.fill.domain, scene.membrane);
    return double(probe.particles().size()) * std::ceil(end_time / probe.next_time_step());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string(e.what()) + " (" + where + ")");
  }
}

namespace {

// The membrane's points with their particles' velocities and ids, and the rest lengths of its edges.
MembraneSnapshot membrane_snapshot(const sph::Simulation& simulation) {
  MembraneSnapshot m{simulation.membrane_contour(), {}, simulation.membrane().rest_length, {}};
  const sph::Particles& particles = simulation.particles();
  for (std::uint32_t i : simulation.membrane_ring()) {
    m.velocity.push_back({particles.vx[i], particles.vy[i]});
    m.id.push_back(long(particles.id[i]));
  }
  return m;
}

// The diagnostics' fields by name: one list for a checkpoint's record and back.
const std::vector<std::pair<const char*, double CellDiagnostics::*>>& diagnostic_fields() {
  static const std::vector<std::pair<const char*, double CellDiagnostics::*>> fields = {
      {"time", &CellDiagnostics::time},
      {"centroid_x", &CellDiagnostics::centroid_x},
      {"centroid_y", &CellDiagnostics::centroid_y},
      {"u_cell", &CellDiagnostics::u_cell},
      {"v_cell", &CellDiagnostics::v_cell},
      {"area", &CellDiagnostics::area},
      {"perimeter", &CellDiagnostics::perimeter},
      {"area_drift", &CellDiagnostics::area_drift},
      {"perimeter_drift", &CellDiagnostics::perimeter_drift},
      {"di_extents", &CellDiagnostics::di_extents},
      {"di_axes", &CellDiagnostics::di_axes},
      {"length_x", &CellDiagnostics::length_x},
      {"length_y", &CellDiagnostics::length_y},
      {"rear_x", &CellDiagnostics::rear_x},
      {"front_x", &CellDiagnostics::front_x},
      {"max_strain", &CellDiagnostics::max_strain},
      {"bending_measure", &CellDiagnostics::bending_measure},
      {"rear_dimple", &CellDiagnostics::rear_dimple},
      {"front_dimple", &CellDiagnostics::front_dimple},
      {"self_crossing", &CellDiagnostics::self_crossing},
      {"u_mean", &CellDiagnostics::u_mean}};
  return fields;
}

void add_diagnostics(RunRecord& record, const std::string& name, const std::vector<CellDiagnostics>& series) {
  for (const auto& [field, member] : diagnostic_fields()) {
    std::vector<double>& values = record.arrays[name + "_" + field];
    for (const CellDiagnostics& d : series) values.push_back(d.*member);
  }
  std::vector<double>& leaked = record.arrays[name + "_leaked"];
  for (const CellDiagnostics& d : series) leaked.push_back(double(d.leaked));
}

std::vector<CellDiagnostics> diagnostics_from(const RunRecord& record, const std::string& name) {
  std::vector<CellDiagnostics> series(record.array(name + "_leaked").size());
  for (const auto& [field, member] : diagnostic_fields()) {
    const std::vector<double>& values = record.array(name + "_" + field);
    for (std::size_t k = 0; k < series.size(); ++k) series[k].*member = values.at(k);
  }
  const std::vector<double>& leaked = record.array(name + "_leaked");
  for (std::size_t k = 0; k < series.size(); ++k) series[k].leaked = static_cast<std::size_t>(leaked[k]);
  return series;
}

// What a cell run has recorded so far (every diagnostic, the snapshots' contours, the drifts, the
// last diagnostics), and back.
RunRecord cell_run_record(const CellRunResult& run, const CellDiagnostics& last, double wall_time) {
  RunRecord r;
  add_diagnostics(r, "history", run.history);
  add_diagnostics(r, "snapshots", run.at_snapshots);
  add_diagnostics(r, "last", {last});
  for (std::size_t k = 0; k < run.contours.size(); ++k) {
    r.arrays["contour" + std::to_string(k) + "_x"] = run.contours[k].x;
    r.arrays["contour" + std::to_string(k) + "_y"] = run.contours[k].y;
  }
  r.numbers["max_area_drift"] = run.max_area_drift;
  r.numbers["max_perimeter_drift"] = run.max_perimeter_drift;
  r.numbers["max_leaked"] = double(run.max_leaked);
  r.numbers["self_crossings"] = double(run.self_crossings);
  r.numbers["stopped_early"] = run.stopped_early ? 1.0 : 0.0;
  r.numbers["wall_time"] = wall_time;
  return r;
}

void restore_cell_run(const RunRecord& r, CellRunResult& run, CellDiagnostics& last) {
  run.history = diagnostics_from(r, "history");
  run.at_snapshots = diagnostics_from(r, "snapshots");
  last = diagnostics_from(r, "last").at(0);
  run.contours.resize(run.at_snapshots.size());
  for (std::size_t k = 0; k < run.contours.size(); ++k) {
    run.contours[k].x = r.array("contour" + std::to_string(k) + "_x");
    run.contours[k].y = r.array("contour" + std::to_string(k) + "_y");
  }
  run.max_area_drift = r.number("max_area_drift");
  run.max_perimeter_drift = r.number("max_perimeter_drift");
  run.max_leaked = static_cast<std::size_t>(r.number("max_leaked"));
  run.self_crossings = static_cast<std::size_t>(r.number("self_crossings"));
  run.stopped_early = r.number("stopped_early") != 0.0;
  run.wall_time = r.number("wall_time");
}

}  // namespace

namespace {

CellRunResult describe_cell_run(const CellScene& scene, const std::string& tag) {
  CellRunResult run;
  run.tag = tag;
  run.set = scene.set;
  run.groups = scene.groups;
  run.membrane_modulus = scene.membrane_modulus;
  run.spring_constant = scene.spring_constant;
  run.channel_velocity = scene.channel_velocity;
  return run;
}

RunRecord finished_cell_run_record(const CellRunResult& run) {
  RunRecord r = cell_run_record(run, run.history.back(), run.wall_time);
  r.numbers["particles"] = double(run.particles);
  r.numbers["membrane_particles"] = double(run.membrane_particles);
  r.numbers["first_time_step"] = run.first_time_step;
  r.numbers["steps"] = double(run.steps);
  r.numbers["pair_interactions"] = double(run.pair_interactions);
  r.numbers["viscous_solves"] = double(run.viscous_solves);
  r.numbers["viscous_iterations"] = double(run.viscous_iterations);
  r.numbers["advection_steps"] = double(run.advection_steps);
  r.numbers["steady_change"] = run.steady_change;
  r.numbers["parachute"] = run.parachute ? 1.0 : 0.0;
  return r;
}

CellRunResult cell_run_from_record(const RunRecord& r, CellRunResult run) {
  CellDiagnostics last;
  restore_cell_run(r, run, last);
  run.particles = static_cast<std::size_t>(r.number("particles"));
  run.membrane_particles = static_cast<std::size_t>(r.number("membrane_particles"));
  run.first_time_step = r.number("first_time_step");
  run.steps = static_cast<std::uint64_t>(r.number("steps"));
  run.pair_interactions = static_cast<std::uint64_t>(r.number("pair_interactions"));
  run.viscous_solves = static_cast<std::uint64_t>(r.number("viscous_solves"));
  run.viscous_iterations = static_cast<std::uint64_t>(r.number("viscous_iterations"));
  run.advection_steps = static_cast<std::uint64_t>(r.number("advection_steps"));
  run.steady_change = r.number("steady_change");
  run.parachute = r.number("parachute") != 0.0;
  return run;
}

}  // namespace

std::vector<double> cell_run_stops(double end_time, double diagnostics_interval,
                                   const std::vector<double>& snapshot_times) {
  std::vector<double> stops;
  for (long k = 1; k * diagnostics_interval < end_time * (1.0 - 1e-12); ++k) stops.push_back(k * diagnostics_interval);
  stops.insert(stops.end(), snapshot_times.begin(), snapshot_times.end());
  stops.push_back(end_time);
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end(),
                          [&](double a, double b) { return std::abs(a - b) <= 1e-12 * end_time; }),
              stops.end());
  return stops;
}

CellRunResult run_cell_scene(CellScene scene, const CellRunOptions& options, const OutputDirectory& out,
                             Progress& progress) {
  CellRunResult run = describe_cell_run(scene, options.tag);
  sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain, scene.membrane);
  run.particles = simulation.particles().size();
  run.membrane_particles = simulation.membrane().size();
  run.first_time_step = simulation.next_time_step();

  const std::vector<double> stops = cell_run_stops(options.end_time, options.diagnostics_interval, options.snapshot_times);
  const double interval = options.diagnostics_interval;

  PvdCollection particles_pvd(out.file("vtk/" + options.tag + ".pvd")),
      membrane_pvd(out.file("vtk/" + options.tag + "_membrane.pvd"));
  std::size_t snapshot = 0;
  auto write_snapshot = [&](const std::string& suffix) {
    const std::string stem = options.tag + "_" + suffix;
    write_particle_snapshot(out.file("vtk/" + stem + ".vtp"), simulation.particles(), simulation.time());
    write_membrane_snapshot(out.file("vtk/" + stem + "_membrane.vtp"), membrane_snapshot(simulation), simulation.time());
    particles_pvd.add(simulation.time(), stem + ".vtp");
    membrane_pvd.add(simulation.time(), stem + "_membrane.vtp");
  };
  auto record = [&](const CellDiagnostics& d) {
    run.max_area_drift = std::max(run.max_area_drift, std::abs(d.area_drift));
    run.max_perimeter_drift = std::max(run.max_perimeter_drift, std::abs(d.perimeter_drift));
    run.max_leaked = std::max(run.max_leaked, d.leaked);
    run.self_crossings += d.self_crossing != 0.0;
  };

  CellDiagnostics last;
  // A restart continues the run from its checkpoint, with what it had recorded.
  RunRecord restored_record;
  const auto restored = options.checkpoints ? options.checkpoints->restore(options.tag, simulation, restored_record)
                                            : Checkpoints::Restored::nothing;
  const std::string what = options.tag;
  if (restored == Checkpoints::Restored::nothing) {
    last = diagnose_cell(simulation, scene, std::numeric_limits<double>::quiet_NaN());
    run.history.push_back(last);
    record(last);
    if (options.snapshots) write_snapshot("initial");
  } else {
    restore_cell_run(restored_record, run, last);
    progress.advance(double(simulation.particles().size()) * double(simulation.steps()), what);
    if (options.snapshots) {  // the collections of the snapshots written before the stop
      particles_pvd.add(0.0, options.tag + "_initial.vtp");
      membrane_pvd.add(0.0, options.tag + "_initial_membrane.vtp");
      for (std::size_t k = 0; k < run.at_snapshots.size(); ++k) {
        const std::string stem = options.tag + "_t" + std::to_string(k);
        particles_pvd.add(run.at_snapshots[k].time, stem + ".vtp");
        membrane_pvd.add(run.at_snapshots[k].time, stem + "_membrane.vtp");
      }
    }
    snapshot = run.at_snapshots.size();
  }
  const double wall_time_before = run.wall_time;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  try {
    for (double stop : stops) {
      if (restored == Checkpoints::Restored::finished) break;
      // Stops before the checkpoint's time were recorded before it (a stop at its time was not:
      // the checkpoint was written by the step that reached it, before its diagnostics).
      if (stop < simulation.time()) continue;
      simulation.advance_to(stop, [&](const sph::Simulation& s) {
        progress.advance(double(s.particles().size()), what);
        if (options.checkpoints)
          options.checkpoints->after_step(options.tag, s,
                                          [&] { return cell_run_record(run, last, wall_time_before + elapsed()); });
      });
      progress.revise_run(simulation.time() / options.end_time);  // extrapolated from the mean step so far
      last = diagnose_cell(simulation, scene, last.centroid_x);
      record(last);
      const bool is_snapshot = std::any_of(options.snapshot_times.begin(), options.snapshot_times.end(),
                                           [&](double t) { return std::abs(t - stop) <= 1e-12 * options.end_time; });
      const bool on_interval = std::abs(stop / interval - std::round(stop / interval)) < 1e-9 ||
                               std::abs(stop - options.end_time) <= 1e-12 * options.end_time;
      if (on_interval) run.history.push_back(last);
      if (is_snapshot) {
        run.at_snapshots.push_back(last);
        run.contours.push_back(simulation.membrane_contour());
        if (options.snapshots) write_snapshot("t" + std::to_string(snapshot));
        ++snapshot;
      }
      if (options.stop_when && options.stop_when(last, run.history)) {
        if (!on_interval) run.history.push_back(last);
        run.stopped_early = stop < options.end_time * (1.0 - 1e-12);
        break;
      }
    }
  } catch (const sph::InstabilityError&) {
    write_particle_snapshot(out.file("vtk/" + options.tag + "_unstable.vtp"), simulation.particles(),
                            simulation.time());
    throw;
  }
  if (restored != Checkpoints::Restored::finished) {
    run.wall_time = wall_time_before + elapsed();
    if (options.checkpoints) options.checkpoints->finish(options.tag, simulation, cell_run_record(run, last, run.wall_time));
  }
  run.steps = simulation.steps();
  run.pair_interactions = simulation.pair_interactions();
  run.viscous_solves = simulation.viscous_solves();
  run.viscous_iterations = simulation.viscous_iterations();
  run.advection_steps = simulation.advection_steps();

  // Steady state: the cell velocity at the end against its value at 4/5 of the run.
  const double t_check = 0.8 * last.time;
  const CellDiagnostics* earlier = &run.history.front();
  for (const CellDiagnostics& d : run.history)
    if (d.time <= t_check * (1.0 + 1e-12)) earlier = &d;
  run.steady_change = std::abs(last.u_cell - earlier->u_cell) / std::abs(last.u_cell);
  run.parachute = is_parachute(last);
  return run;
}

std::vector<CellRunResult> run_cell_scenes(std::vector<PlannedCellRun> plan, Checkpoints& checkpoints,
                                           const OutputDirectory& out, const RunContext& context,
                                           const std::string& study) {
  std::vector<double> work;
  std::vector<CellRunResult> described;  // what rank 0 puts each run's record onto
  for (const PlannedCellRun& planned : plan) {
    work.push_back(planned.work);
    described.push_back(describe_cell_run(planned.scene, planned.options.tag));
  }
  const RankSweep ranks(work, context);
  Progress progress(ranks.my_work(), progress_label(study, context), context.rank == 0);
  const std::vector<nlohmann::json> records = ranks.run([&](std::size_t k) {
    CellRunOptions options = plan[k].options;
    options.checkpoints = &checkpoints;
    progress.begin_run(plan[k].work);
    const nlohmann::json record =
        to_json(finished_cell_run_record(run_cell_scene(std::move(plan[k].scene), options, out, progress)));
    progress.end_run();
    return record;
  });
  progress.finish();
  std::vector<CellRunResult> runs;
  if (context.rank != 0) return runs;
  for (std::size_t k = 0; k < plan.size(); ++k)
    runs.push_back(cell_run_from_record(record_from_json(records[k]), described[k]));
  return runs;
}

void write_cell_diagnostics(Hdf5File& h5, const std::string& group, const std::vector<CellDiagnostics>& history) {
  auto column = [&](const std::string& name, auto field) {
    std::vector<double> values;
    for (const CellDiagnostics& d : history) values.push_back(field(d));
    h5.write(group, name, values);
  };
  column("time", [](const CellDiagnostics& d) { return d.time; });
  column("centroid_x", [](const CellDiagnostics& d) { return d.centroid_x; });
  column("centroid_y", [](const CellDiagnostics& d) { return d.centroid_y; });
  column("u_cell", [](const CellDiagnostics& d) { return d.u_cell; });
  column("v_cell", [](const CellDiagnostics& d) { return d.v_cell; });
  column("u_mean", [](const CellDiagnostics& d) { return d.u_mean; });
  column("velocity_ratio", [](const CellDiagnostics& d) { return d.velocity_ratio(); });
  column("area", [](const CellDiagnostics& d) { return d.area; });
  column("perimeter", [](const CellDiagnostics& d) { return d.perimeter; });
  column("area_drift", [](const CellDiagnostics& d) { return d.area_drift; });
  column("perimeter_drift", [](const CellDiagnostics& d) { return d.perimeter_drift; });
  column("di_extents", [](const CellDiagnostics& d) { return d.di_extents; });
  column("di_axes", [](const CellDiagnostics& d) { return d.di_axes; });
  column("rear_dimple", [](const CellDiagnostics& d) { return d.rear_dimple; });
  column("front_dimple", [](const CellDiagnostics& d) { return d.front_dimple; });
  column("leaked", [](const CellDiagnostics& d) { return double(d.leaked); });
  column("self_crossing", [](const CellDiagnostics& d) { return d.self_crossing; });
  column("rear_x", [](const CellDiagnostics& d) { return d.rear_x; });
  column("front_x", [](const CellDiagnostics& d) { return d.front_x; });
  column("max_strain", [](const CellDiagnostics& d) { return d.max_strain; });
  column("bending_measure", [](const CellDiagnostics& d) { return d.bending_measure; });
}

namespace {
// The dimensionless groups by the names results.h5 and summary.json give them.
std::vector<std::pair<const char*, double>> named_groups(const DimensionlessGroups& g) {
  return {{"capillary_number", g.capillary_number}, {"confinement", g.confinement},
          {"viscosity_ratio", g.viscosity_ratio},   {"density_ratio", g.density_ratio},
          {"reduced_area", g.reduced_area},         {"reynolds_number", g.reynolds_number},
          {"bending_number", g.bending_number},     {"perimeter_number", g.perimeter_number}};
}
}  // namespace

void write_cell_run(Hdf5File& h5, const CellRunResult& run) {
  const std::string g = run.tag;
  h5.attribute(g, "parameter_set", run.set);
  for (const auto& [name, value] : named_groups(run.groups)) h5.attribute(g, name, value);
  h5.attribute(g, "membrane_modulus_N_per_m", run.membrane_modulus);
  h5.attribute(g, "spring_constant_N_per_m2", run.spring_constant);
  write_cell_diagnostics(h5, g + "/diagnostics", run.history);
  write_cell_diagnostics(h5, g + "/snapshots", run.at_snapshots);
  for (std::size_t k = 0; k < run.contours.size(); ++k) {
    const std::string c = g + "/contours/t" + std::to_string(k);
    h5.attribute(c, "time_s", run.at_snapshots[k].time);
    h5.write(c, "x", run.contours[k].x);
    h5.write(c, "y", run.contours[k].y);
  }
}

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

nlohmann::json cell_run_json(const CellRunResult& run) {
  nlohmann::json j;
  j["tag"] = run.tag;
  j["parameter_set"] = run.set;
  for (const auto& [name, value] : named_groups(run.groups)) j["groups"][name] = value;
  j["membrane_modulus_N_per_m"] = run.membrane_modulus;
  j["spring_constant_N_per_m2"] = run.spring_constant;
  j["channel_velocity_m_per_s"] = run.channel_velocity;
  const CellDiagnostics& end = run.history.back();
  j["final"] = {{"time_s", end.time},
                {"centroid_x_m", end.centroid_x},
                {"centroid_y_m", end.centroid_y},
                {"u_cell_m_per_s", end.u_cell},
                {"u_mean_m_per_s", end.u_mean},
                {"velocity_ratio", end.velocity_ratio()},
                {"di_extents", end.di_extents},
                {"di_axes", end.di_axes},
                {"rear_dimple_m", end.rear_dimple},
                {"front_dimple_m", end.front_dimple},
                {"area_drift", end.area_drift},
                {"perimeter_drift", end.perimeter_drift}};
  for (const CellDiagnostics& d : run.at_snapshots)
    j["snapshots"].push_back({{"time_s", d.time},
                              {"centroid_x_m", d.centroid_x},
                              {"u_cell_m_per_s", d.u_cell},
                              {"velocity_ratio", d.velocity_ratio()},
                              {"di_extents", d.di_extents},
                              {"di_axes", d.di_axes},
                              {"rear_dimple_m", d.rear_dimple},
                              {"front_dimple_m", d.front_dimple},
                              {"parachute", is_parachute(d)}});
  j["max_abs_area_drift"] = run.max_area_drift;
  j["max_abs_perimeter_drift"] = run.max_perimeter_drift;
  j["max_leaked_particles"] = run.max_leaked;
  j["membrane_self_crossings"] = run.self_crossings;
  j["steady_change"] = run.steady_change;
  j["steady"] = run.steady_change < 0.01;
  j["parachute"] = run.parachute;
  j["particles"] = run.particles;
  j["membrane_particles"] = run.membrane_particles;
  j["steps"] = run.steps;
  j["first_time_step_s"] = run.first_time_step;
  j["wall_time_s"] = run.wall_time;
  j["pair_interactions"] = run.pair_interactions;
  j["viscous_solves"] = run.viscous_solves;
  j["viscous_iterations"] = run.viscous_iterations;
  j["advection_steps"] = run.advection_steps;
  j["pair_interactions_per_s"] = double(run.pair_interactions) / run.wall_time;
  j["particle_steps_per_s"] = run.particle_steps_per_second();
  return j;
}

namespace {
const std::string cell_model = "each cell at rest (its rest area A0 and perimeter L0, the membrane a simple ring)";
const CheckDefinition area_drift_check{
    "area_drift", "max |A/A0 - 1| of each cell over the run", "", BoundKind::at_most, "5e-3", "5e-3", cell_model,
    "the cytoplasm is incompressible and the area penalty holds A0; five times the weakly compressible density "
    "variation (Mach^2 ~ 1e-3) the SPH cytoplasm may show"};
const CheckDefinition perimeter_drift_check{
    "perimeter_drift", "max |L/L0 - 1| of each membrane over the run", "", BoundKind::at_most, "1e-2", "1e-2",
    cell_model,
    "the red cell's membrane is all but inextensible (the bilayer ruptures at 3-4% areal strain); 1% is what the "
    "springs and the perimeter penalty must hold"};
const CheckDefinition leak_check{
    "leaks", "largest number of particles on the wrong side of a membrane at a diagnostics time", "",
    BoundKind::at_most, "0", "0", cell_model,
    "no plasma crosses a membrane, nor cytoplasm, nor one cell into another (a winding-number test of every "
    "particle; with membrane_check_interval = 0 the run is not stopped at the first)"};
const CheckDefinition self_crossing_check{
    "self_crossing", "diagnostics times at which a membrane crossed itself", "", BoundKind::at_most, "0", "0",
    cell_model, "a membrane is a simple closed curve; a crossing ring is a broken model"};
}  // namespace

const CheckDefinition velocity_ratio_check{
    "velocity_ratio", "U_cell / U_mean at the end of the run (U_mean of the same run)", "", BoundKind::within,
    "1,1.5", "1,1.5", "the Poiseuille flow of the same channel: its mean and its centreline velocity, 1.5 U_mean",
    "a cell centred in Poiseuille flow moves faster than the mean (it sits where the fluid is fastest: the Fahraeus "
    "effect) and slower than the centreline, 1.5 U_mean in 2D"};

namespace {
const std::string parachute_reference = "the parachute of the thesis (fig. 4-8) and of Secomb et al. 1986";
}  // namespace

const CheckDefinition rear_dimple_check{
    "parachute_rear_dimple", "rear dimple / the cell's length along the flow, at the end", "", BoundKind::at_least,
    number(parachute_rear_dimple), number(parachute_rear_dimple), parachute_reference,
    "a parachute's rear face is concave, its dimple deeper than a tenth of the cell's length (the biconcave rest "
    "shape across the flow has no dimple on the flow's axis at the rear deeper than that once it has turned)"};
const CheckDefinition front_dimple_check{
    "parachute_front_dimple", "front dimple / the cell's length along the flow, at the end", "", BoundKind::at_most,
    number(parachute_front_dimple), number(parachute_front_dimple), parachute_reference,
    "a parachute's front face is convex: a dimple under 2% of the length is the membrane particles' spacing"};
const CheckDefinition steady_check{
    "steady", "|U_cell(end) - U_cell(0.8 end)| / U_cell(end)", "", BoundKind::at_most, "1e-2", "1e-2",
    "the cell's own velocity a fifth of the run earlier",
    "a steady shape moves at a steady speed; 1% is the scatter of the particles' instantaneous velocities"};

void declare_cell_checks(ParameterSet& p, bool quick, bool perimeter) {
  for (const CheckDefinition* d : {&area_drift_check, &perimeter_drift_check, &leak_check, &self_crossing_check})
    if (perimeter || d != &perimeter_drift_check) declare_check(p, *d, quick);
}

void check_cell_model(Verdict& verdict, const std::string& where, double max_area_drift, double max_perimeter_drift,
                      std::size_t max_leaked, std::size_t self_crossings, bool perimeter, bool area) {
  if (area) verdict.add(area_drift_check, where, max_area_drift);
  if (perimeter) verdict.add(perimeter_drift_check, where, max_perimeter_drift);
  verdict.add(leak_check, where, double(max_leaked));
  verdict.add(self_crossing_check, where, double(self_crossings));
}

void check_cell_run(Verdict& verdict, const CellRunResult& run, bool perimeter, bool area) {
  check_cell_model(verdict, run.tag, run.max_area_drift, run.max_perimeter_drift, run.max_leaked, run.self_crossings,
                   perimeter, area);
}

void declare_cell_run_parameters(ParameterSet& p, const std::string& end_time, const std::string& snapshot_times,
                                 const std::string& diagnostics_interval) {
  p.declare_real("end_time", end_time, "s", "physical time the run ends at", 0.0, false);
  p.declare_real_list("snapshot_times", snapshot_times, "s",
                      "times of the particle and membrane snapshots (the thesis's figures)", 0.0, false);
  p.declare_real("diagnostics_interval", diagnostics_interval, "s", "interval of the diagnostics time series", 0.0,
                 false);
  p.declare_flag("snapshots", true, "write VTK particle and membrane snapshots at the snapshot times");
}

CellRunOptions cell_run_options(const ParameterSet& p, const std::string& tag) {
  CellRunOptions o;
  o.end_time = p.real("end_time");
  o.snapshot_times = p.real_list("snapshot_times");
  o.diagnostics_interval = p.real("diagnostics_interval");
  o.snapshots = p.flag("snapshots");
  o.tag = tag;
  if (o.snapshot_times.back() > o.end_time * (1.0 + 1e-12)) {
    std::ostringstream m;
    m << "parameter 'snapshot_times': the last, " << o.snapshot_times.back() << " s, is after end_time = " << o.end_time
      << " s; allowed: times <= end_time";
    throw InputError(m.str());
  }
  if (o.diagnostics_interval > o.end_time) {
    std::ostringstream m;
    m << "parameter 'diagnostics_interval' = " << o.diagnostics_interval << " s is longer than end_time = "
      << o.end_time << " s; allowed: <= end_time";
    throw InputError(m.str());
  }
  return o;
}

std::vector<std::string> chosen_parameter_sets(const ParameterSet& p) {
  std::vector<std::string> sets;
  for (const std::string& name : p.text_list("parameter_sets")) {
    const auto& known = cell_parameter_sets();
    if (std::find(known.begin(), known.end(), name) == known.end() ||
        std::find(sets.begin(), sets.end(), name) != sets.end())
      throw InputError("parameter 'parameter_sets' = '" + p.text("parameter_sets") + "': '" + name +
                       "' is unknown or repeated; allowed: a comma-separated list of thesis, physiological");
    sets.push_back(name);
  }
  if (sets.empty()) throw InputError("parameter 'parameter_sets' is empty; allowed: thesis, physiological");
  return sets;
}

Table cell_groups_table(const std::vector<CellRunResult>& runs) {
  Table t({"run", "E_s [N/m]", "k [N/m^2]", "U_max [mm/s]", "Ca", "2R0/W", "lambda", "rho_in/rho_out",
           "reduced area", "Re", "kb/(E_s R0^2)", "kL/E_s"});
  for (const CellRunResult& r : runs)
    t.add_row({r.tag, Table::scientific(r.membrane_modulus, 2), Table::scientific(r.spring_constant, 2),
               Table::fixed(r.channel_velocity * 1e3, 3), Table::scientific(r.groups.capillary_number, 2),
               Table::fixed(r.groups.confinement, 3), Table::fixed(r.groups.viscosity_ratio, 2),
               Table::fixed(r.groups.density_ratio, 3), Table::fixed(r.groups.reduced_area, 3),
               Table::scientific(r.groups.reynolds_number, 2), Table::scientific(r.groups.bending_number, 2),
               Table::scientific(r.groups.perimeter_number, 2)});
  return t;
}

Table cell_outcome_table(const std::vector<CellRunResult>& runs) {
  Table t({"run", "max |area drift|", "max |perimeter drift|", "leaked", "self-crossings", "steady change", "parachute",
           "particles", "steps", "wall time [s]", "particle-steps/s"});
  for (const CellRunResult& r : runs)
    t.add_row({r.tag, Table::scientific(r.max_area_drift, 2), Table::scientific(r.max_perimeter_drift, 2),
               std::to_string(r.max_leaked), std::to_string(r.self_crossings), Table::scientific(r.steady_change, 2),
               r.parachute ? "yes" : "no",
               std::to_string(r.particles), std::to_string(r.steps), Table::fixed(r.wall_time, 1),
               Table::scientific(r.particle_steps_per_second(), 2)});
  return t;
}

}  // namespace studies
