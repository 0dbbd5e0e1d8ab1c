// Study `capsule-reference` (issue 5, item 2): the parachute scene's cell as a finite-element
// immersed-boundary capsule (reference_fem/immersed_capsule.h), the mesh-based reference for cell
// shapes. The channel, the cell's rest shape and place, the membrane laws and the driving are the
// parachute scene's (studies/cell_scene.h, physics.md section 3), read from the same parameters;
// what the capsule cannot take differs and is said in the summary: one viscosity inside and out
// (the plasma's; the physiological set's cytoplasm is 5x more viscous), no area penalty (the flow
// is incompressible), the spring constant k = E_s / l0 at the markers' own rest spacing. Each
// parameter set runs on a ladder of meshes (markers at half the mesh spacing) to its end time;
// the steady shape of each mesh is compared with the finest one's (symmetric Hausdorff and mean
// distance, coupling/shape_distance.h), which says how far the reference itself is from converged.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cell_run.h"
#include "cell_scene.h"
#include "coupling/red_cell_shape.h"
#include "coupling/shape_distance.h"
#include "hdf5_file.h"
#include "input_error.h"
#include "output_directory.h"
#include "progress.h"
#include "reference_fem/immersed_capsule.h"
#include "study.h"
#include "table.h"
#include "vtk_snapshot.h"

namespace studies {

namespace {

struct CapsuleRun {
  std::string set;
  int cells_across = 0;
  std::size_t markers = 0;
  unsigned long unknowns = 0;
  long steps = 0;
  double time_step = 0.0, wall_time = 0.0;
  std::vector<CellDiagnostics> history;       // at t = 0 and every diagnostics interval
  std::vector<CellDiagnostics> at_snapshots;
  std::vector<sph::Contour> contours;         // at the snapshot times
  double steady_change = 0.0;
  bool parachute = false;
  coupling::ShapeDistance to_finest;          // of the last contour, both centred
};

class CapsuleReferenceStudy : public Study {
 public:
  std::string name() const override { return "capsule-reference"; }
  std::string summary() const override {
    return "the parachute's cell as a finite-element immersed-boundary capsule (deal.II, Stokes) on a ladder of meshes: "
           "its steady shape, the mesh-based reference for cell shapes (issue 5)";
  }
  std::string plot_script() const override { return "plot_capsule_reference.py"; }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::parachute, quick);
    p.set_default("parameter_sets", "physiological");
    p.declare_integer_list("mesh_cells_across", quick ? "8,12" : "10,20,30",
                           "the mesh ladder: square cells, this many across the channel, one run each; the last is "
                           "the finest, the others are compared with it",
                           2, 400);
    p.declare_real("marker_spacing_ratio", "0.5", "", "the markers' rest spacing over the mesh spacing", 0.05, false,
                   1.0, true);
    p.declare_real("end_time", quick ? "0.01" : "0.02", "s", "time the capsule is run to", 0.0, false);
    p.declare_real_list("snapshot_times", quick ? "0.005,0.01" : "0.005,0.01,0.015,0.02", "s",
                        "times of the contours kept (results.h5, vtk/), the last at the end time", 0.0, false);
    p.declare_real("diagnostics_interval", quick ? "5e-4" : "1e-3", "s", "time between diagnostics", 0.0, false);
  }

  void validate(const ParameterSet& p) const override {
    const std::vector<double> snapshots = p.real_list("snapshot_times");
    const double end = p.real("end_time");
    for (double t : snapshots)
      if (t > end * (1.0 + 1e-12))
        throw InputError("parameter 'snapshot_times' holds " + number(t) + " s after the end time " + number(end) +
                         " s; allowed: times <= end_time");
    if (std::abs(snapshots.back() - end) > 1e-12 * end)
      throw InputError("parameter 'snapshot_times': the last, " + number(snapshots.back()) +
                       " s, must be the end time " + number(end) + " s (the steady shape is compared)");
    const std::vector<long> meshes = p.integer_list("mesh_cells_across");
    if (meshes.size() < 2)
      throw InputError("parameter 'mesh_cells_across' = '" + p.text("mesh_cells_across") +
                       "': allowed: at least two meshes, increasing (the finest is the reference of the others)");
    for (std::size_t k = 1; k < meshes.size(); ++k)
      if (meshes[k] <= meshes[k - 1])
        throw InputError("parameter 'mesh_cells_across' = '" + p.text("mesh_cells_across") + "': allowed: increasing");
    for (const std::string& set : chosen_parameter_sets(p)) {
      const CellScene scene = make_cell_scene(CellSceneKind::parachute, set, p);
      for (long n : meshes) {
        try {
          capsule_parameters(p, scene, int(n)).check();
        } catch (const std::invalid_argument& e) {
          throw InputError(std::string(e.what()) + " (" + set + " set, " + std::to_string(n) + " cells across)");
        }
      }
    }
  }

  void run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<long> meshes = p.integer_list("mesh_cells_across");
    const std::vector<std::string> sets = chosen_parameter_sets(p);
    // Work: unknowns (n^2) times steps (n: the time step goes with the marker spacing).
    double work = 0.0;
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (long n : meshes) work += double(n) * double(n) * double(n);
    Progress progress(work, name());
    std::vector<CapsuleRun> runs;
    Hdf5File h5(out.file("results.h5"));
    for (const std::string& set : sets) {
      const CellScene scene = make_cell_scene(CellSceneKind::parachute, set, p);
      const std::size_t first = runs.size();
      for (long n : meshes) {
        runs.push_back(run_capsule(p, scene, int(n), out, progress));
        write_run(h5, runs.back());
      }
      // The steady shape of each mesh against the finest one's, both centred.
      const sph::Contour& finest = runs.back().contours.back();
      double cx = 0.0, cy = 0.0;
      finest.centroid(cx, cy);
      for (std::size_t k = first; k < runs.size(); ++k)
        runs[k].to_finest = coupling::compare_shapes(coupling::centred(runs[k].contours.back(), cx, cy), finest);
    }
    progress.finish();
    h5.close();
    write_summary(out, p, context, runs);
  }

 private:

  // The capsule of `scene`'s cell on a mesh of n cells across.
  static reference_fem::CapsuleParameters capsule_parameters(const ParameterSet& p, const CellScene& scene, int n) {
    reference_fem::CapsuleParameters c;
    const coupling::ChannelGeometry& channel = scene.channel;
    c.period = channel.period;
    c.width = channel.narrowest_width();
    c.y_min = channel.lower_wall(0.0);
    c.viscosity = scene.plasma_viscosity;
    c.body_force_density = scene.plasma_density * scene.physics.body_force.x;
    c.cells_across = n;
    const coupling::EvansFungShape shape;
    const double spacing = p.real("marker_spacing_ratio") * c.width / n;
    const int markers = std::max(16, int(std::lround(shape.perimeter() / spacing)));
    // Centred where the SPH cell starts.
    c.rest = shape.contour(markers, scene.initial_centroid_x, scene.initial_centroid_y,
                           p.real("cell_angle") * M_PI / 180.0);
    c.laws = scene.membrane.laws;
    c.laws.spring_constant = scene.membrane_modulus / (c.rest.perimeter() / markers);
    c.laws.area_modulus = 0.0;
    c.laws.repulsion_strength = 0.0;
    c.laws.repulsion_range = 0.0;
    return c;
  }

  CapsuleRun run_capsule(const ParameterSet& p, const CellScene& scene, int n, const OutputDirectory& out,
                         Progress& progress) const {
    const reference_fem::CapsuleParameters parameters = capsule_parameters(p, scene, n);
    CapsuleRun run;
    run.set = scene.set;
    run.cells_across = n;
    run.markers = parameters.rest.size();
    const auto start = std::chrono::steady_clock::now();
    reference_fem::ImmersedCapsule capsule(parameters);
    run.unknowns = capsule.unknowns();
    run.time_step = capsule.time_step();
    const double rest_area = parameters.rest.area(), rest_perimeter = parameters.rest.perimeter();
    auto diagnose = [&] {
      CellDiagnostics d = shape_diagnostics(capsule.contour(), rest_area, rest_perimeter);
      d.time = capsule.time();
      const auto u = capsule.mean_velocity();
      d.u_cell = u[0];
      d.v_cell = u[1];
      d.u_mean = scene.channel_velocity / 1.5;  // the mean flow without the cell: U_max / 1.5
      return d;
    };
    const std::string tag = run.set + "_c" + std::to_string(n);
    PvdCollection pvd;
    run.history.push_back(diagnose());
    write_contour_snapshot(out.file("vtk/" + tag + "_initial.vtp"), capsule.contour(), 0.0);
    pvd.add(0.0, tag + "_initial.vtp");
    const double end = p.real("end_time"), interval = p.real("diagnostics_interval");
    const std::vector<double> snapshots = p.real_list("snapshot_times");
    const std::vector<double> stops = cell_run_stops(end, interval, snapshots);
    const double work = double(n) * double(n) * double(n);
    double done = 0.0;
    for (double stop : stops) {
      capsule.advance_to(stop);
      const CellDiagnostics d = diagnose();
      run.history.push_back(d);
      for (double t : snapshots)
        if (std::abs(t - stop) <= 1e-12 * end) {
          const std::string file = tag + "_t" + std::to_string(run.contours.size()) + ".vtp";
          write_contour_snapshot(out.file("vtk/" + file), capsule.contour(), stop);
          pvd.add(stop, file);
          run.at_snapshots.push_back(d);
          run.contours.push_back(capsule.contour());
        }
      progress.advance(work * stop / end - done, run.set + " set, " + std::to_string(n) + " cells across");
      done = work * stop / end;
    }
    pvd.write(out.file("vtk/" + tag + ".pvd"));
    run.steps = capsule.steps();
    run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const CellDiagnostics& last = run.history.back();
    const CellDiagnostics* earlier = &run.history.front();
    for (const CellDiagnostics& d : run.history)
      if (d.time <= 0.8 * last.time * (1.0 + 1e-12)) earlier = &d;
    run.steady_change = std::abs(last.u_cell - earlier->u_cell) / std::abs(last.u_cell);
    run.parachute = is_parachute(last);
    return run;
  }

  static void write_run(Hdf5File& h5, const CapsuleRun& run) {
    const std::string group = run.set + "/c" + std::to_string(run.cells_across);
    std::vector<double> t, x, y, u, area, perimeter, di_e, di_a, rear, front;
    for (const CellDiagnostics& d : run.history) {
      t.push_back(d.time);
      x.push_back(d.centroid_x);
      y.push_back(d.centroid_y);
      u.push_back(d.u_cell);
      area.push_back(d.area_drift);
      perimeter.push_back(d.perimeter_drift);
      di_e.push_back(d.di_extents);
      di_a.push_back(d.di_axes);
      rear.push_back(d.rear_dimple);
      front.push_back(d.front_dimple);
    }
    h5.write(group, "time", t);
    h5.write(group, "centroid_x", x);
    h5.write(group, "centroid_y", y);
    h5.write(group, "u_cell", u);
    h5.write(group, "area_drift", area);
    h5.write(group, "perimeter_drift", perimeter);
    h5.write(group, "di_extents", di_e);
    h5.write(group, "di_axes", di_a);
    h5.write(group, "rear_dimple", rear);
    h5.write(group, "front_dimple", front);
    for (std::size_t k = 0; k < run.contours.size(); ++k) {
      const std::string snapshot = group + "/t" + std::to_string(k);
      h5.write(snapshot, "x", run.contours[k].x);
      h5.write(snapshot, "y", run.contours[k].y);
      h5.attribute(snapshot, "time_s", run.at_snapshots[k].time);
    }
    h5.attribute(group, "cells_across", double(run.cells_across));
    h5.attribute(group, "markers", double(run.markers));
  }

  void write_summary(const OutputDirectory& out, const ParameterSet& p, const RunContext& context,
                     const std::vector<CapsuleRun>& runs) const {
    nlohmann::json summary;
    summary["study"] = name();
    summary["quick"] = context.quick;
    summary["threads"] = omp_get_max_threads();
    for (const auto& parameter : p.all()) summary["parameters"][parameter.name] = parameter.value;
    summary["reference"] = "the finest mesh of each parameter set (the others are compared with it)";
    summary["differs_from_the_sph_scene"] =
        "one viscosity inside and out (the plasma's); no area penalty (incompressible flow); the spring constant "
        "E_s / l0 at the markers' rest spacing; the body force rho_plasma F on all the fluid; Stokes flow";
    Table table({"set", "cells across", "markers", "unknowns", "steps", "dt [s]", "U_cell [mm/s]", "DI (extents)",
                 "rear dimple [um]", "front dimple [um]", "parachute", "steady change", "area drift",
                 "Hausdorff to finest [um]", "mean distance [um]", "wall [s]"});
    for (const CapsuleRun& r : runs) {
      const CellDiagnostics& end = r.history.back();
      table.add_row({r.set, std::to_string(r.cells_across), std::to_string(r.markers), std::to_string(r.unknowns),
                     std::to_string(r.steps), Table::scientific(r.time_step, 2), Table::fixed(end.u_cell * 1e3, 4),
                     Table::fixed(end.di_extents, 3), Table::fixed(end.rear_dimple * 1e6, 3),
                     Table::fixed(end.front_dimple * 1e6, 3), r.parachute ? "yes" : "no",
                     Table::scientific(r.steady_change, 2), Table::scientific(end.area_drift, 2),
                     Table::scientific(r.to_finest.hausdorff * 1e6, 2), Table::scientific(r.to_finest.mean * 1e6, 2),
                     Table::fixed(r.wall_time, 1)});
      nlohmann::json j;
      j["set"] = r.set;
      j["cells_across"] = r.cells_across;
      j["markers"] = r.markers;
      j["unknowns"] = r.unknowns;
      j["steps"] = r.steps;
      j["time_step_s"] = r.time_step;
      j["wall_time_s"] = r.wall_time;
      j["u_cell_m_per_s"] = end.u_cell;
      j["centroid_m"] = {end.centroid_x, end.centroid_y};
      j["di_extents"] = end.di_extents;
      j["di_axes"] = end.di_axes;
      j["rear_dimple_m"] = end.rear_dimple;
      j["front_dimple_m"] = end.front_dimple;
      j["parachute"] = r.parachute;
      j["steady_change"] = r.steady_change;
      double max_area = 0.0, max_perimeter = 0.0;
      for (const CellDiagnostics& d : r.history) {
        max_area = std::max(max_area, std::abs(d.area_drift));
        max_perimeter = std::max(max_perimeter, std::abs(d.perimeter_drift));
      }
      j["max_area_drift"] = max_area;
      j["max_perimeter_drift"] = max_perimeter;
      j["to_finest"] = {{"hausdorff_m", r.to_finest.hausdorff}, {"mean_m", r.to_finest.mean},
                        {"area_difference", r.to_finest.area_difference},
                        {"di_extents_difference", r.to_finest.di_extents_difference}};
      summary["runs"].push_back(j);
    }
    out.write_text("summary.json", summary.dump(2) + "\n");
    out.write_table("capsule", table, name() + ": the immersed-boundary capsule at its end time on each mesh");
    std::cout << table.text() << "\nresults in " << out.root() << ": summary.json, results.h5, tables/, vtk/\n";
  }
};

}  // namespace

std::unique_ptr<Study> make_capsule_reference_study() { return std::make_unique<CapsuleReferenceStudy>(); }

}  // namespace studies
