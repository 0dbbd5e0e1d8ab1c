// Study `capsule-reference`: the parachute scene's cell as a finite-element
// immersed-boundary capsule (coupling/immersed_capsule.h), the mesh-based reference for cell
// shapes. The channel, the cell's rest shape and place, the membrane laws and the driving are the
// parachute scene's (studies/scenes/cell_scene.h, docs/physics.md section 3), read from the same parameters;
// what the capsule takes differently is said in the summary (studies/scenes/capsule_run.h: no area
// penalty, the flow being incompressible; k = E_s / l0 at the markers' own rest spacing; the
// viscosity jump smoothed over a band of mesh cells). Each
// parameter set runs on a ladder of meshes (markers at half the mesh spacing) to its end time;
// the steady shape of each mesh is compared with the finest one's (symmetric Hausdorff and mean
// distance, coupling/shape_distance.h), which says how far the reference itself is from converged.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/scenes/capsule_run.h"
#include "studies/scenes/cell_run.h"
#include "studies/scenes/cell_scene.h"
#include "coupling/shape_distance.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

// A capsule run with its steady shape's distance to the finest mesh's.
struct LadderRun {
  CapsuleRun run;
  coupling::ShapeDistance to_finest;  // of the last contour, both centred
};

const CheckDefinition mesh_convergence_check{
    "shape_to_finest", "Hausdorff distance of the steady contour to the finest mesh's, in that mesh's spacings", "",
    BoundKind::at_most, "0.1", "0.1", "the capsule on the finest mesh of the ladder",
    "a reference for SPH shapes held to one particle spacing must itself be known to a tenth of its mesh spacing"};

class CapsuleReferenceStudy : public Study {
 public:
  std::string name() const override { return "capsule-reference"; }
  std::string summary() const override {
    return "the parachute's cell as a finite-element immersed-boundary capsule (deal.II, Stokes) on a ladder of meshes: "
           "its steady shape, the mesh-based reference for cell shapes";
  }
  std::string plot_script() const override { return "plot_capsule_reference.py"; }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::parachute, quick);
    p.set_default("parameter_sets", "physiological");
    p.declare_integer_list("mesh_cells_across", quick ? "8,10" : "10,15,20",
                           "the mesh ladder: square cells, this many across the channel, one run each; the last is "
                           "the finest, the others are compared with it",
                           2, 400);
    p.declare_real("marker_spacing_ratio", "0.5", "", "the markers' rest spacing over the mesh spacing", 0.05, false,
                   1.0, true);
    p.declare_real("viscosity_band", "1", "mesh cells",
                   "half width of the band over which the viscosity goes from the plasma's to the cytoplasm's", 0.5,
                   true, 4.0, true);
    p.declare_real("end_time", quick ? "0.01" : "0.05", "s", "time the capsule is run to", 0.0, false);
    p.declare_real_list("snapshot_times", quick ? "0.005,0.01" : "0.01,0.02,0.03,0.04,0.05", "s",
                        "times of the contours kept (results.h5, vtk/), the last at the end time", 0.0, false);
    p.declare_real("diagnostics_interval", quick ? "5e-4" : "1e-3", "s", "time between diagnostics", 0.0, false);
    declare_check(p, mesh_convergence_check, quick);
    declare_check(p, velocity_ratio_check, quick);
    // The steady parachute on the finest mesh, in the full run (the quick one ends before it forms).
    if (!quick)
      for (const CheckDefinition* d : {&rear_dimple_check, &front_dimple_check, &steady_check}) declare_check(p, *d, quick);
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
          capsule_parameters(p, scene, int(n), p.real("marker_spacing_ratio"), p.real("viscosity_band")).check();
        } catch (const std::invalid_argument& e) {
          throw InputError(std::string(e.what()) + " (" + set + " set, " + std::to_string(n) + " cells across)");
        }
      }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<long> meshes = p.integer_list("mesh_cells_across");
    const std::vector<std::string> sets = chosen_parameter_sets(p);
    // Work: unknowns (n^2) times steps (n: the time step goes with the marker spacing).
    double work = 0.0;
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (long n : meshes) work += double(n) * double(n) * double(n);
    Progress progress(work, name());
    std::vector<LadderRun> runs;
    Verdict verdict(p, name());
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const std::string& set : sets) {
      const CellScene scene = make_cell_scene(CellSceneKind::parachute, set, p);
      const double width = scene.channel.width(0.0);
      const std::size_t first = runs.size();
      for (long n : meshes) {
        const coupling::CapsuleParameters parameters =
            capsule_parameters(p, scene, int(n), p.real("marker_spacing_ratio"), p.real("viscosity_band"));
        runs.push_back({run_capsule(parameters, scene, p.real("end_time"), p.real("diagnostics_interval"),
                                    p.real_list("snapshot_times"), out, progress, double(n) * double(n) * double(n)),
                        {}});
        write_capsule_run(h5, set + "/c" + std::to_string(n), runs.back().run);
      }
      // The steady shape of each mesh against the finest one's, both centred.
      const sph::Contour& finest = runs.back().run.contours.back();
      double cx = 0.0, cy = 0.0;
      finest.centroid(cx, cy);
      for (std::size_t k = first; k < runs.size(); ++k) {
        const CapsuleRun& r = runs[k].run;
        const std::string where = set + ", " + std::to_string(r.cells_across) + " cells across";
        runs[k].to_finest = coupling::compare_shapes(coupling::centred(r.contours.back(), cx, cy), finest);
        if (k + 1 < runs.size())
          verdict.add(mesh_convergence_check, where, runs[k].to_finest.hausdorff / (width / r.cells_across));
        verdict.add(velocity_ratio_check, where, r.history.back().velocity_ratio());
      }
      const CapsuleRun& finest_run = runs.back().run;
      const CellDiagnostics& end = finest_run.history.back();
      if (!context.quick) {
        const std::string where = set + ", " + std::to_string(finest_run.cells_across) + " cells across";
        verdict.add(rear_dimple_check, where, end.rear_dimple / end.length_x);
        verdict.add(front_dimple_check, where, end.front_dimple / end.length_x);
        verdict.add(steady_check, where, finest_run.steady_change);
      }
    }
    progress.finish();
    const std::vector<Check> checks = verdict.checks();
    write_checks(h5, checks);
    h5.close();
    write_summary(out, p, context, runs, checks);
    return checks;
  }

 private:
  void write_summary(const OutputDirectory& out, const ParameterSet& p, const RunContext& context,
                     const std::vector<LadderRun>& runs, const std::vector<Check>& checks) const {
    nlohmann::json summary = summary_head(*this, p, context);
    summary["reference"] = "the finest mesh of each parameter set (the others are compared with it)";
    summary["differs_from_the_sph_scene"] = capsule_differences;
    Table table({"set", "cells across", "markers", "unknowns", "steps", "dt [s]", "U_cell [mm/s]", "U_cell/U_mean", "DI (extents)",
                 "rear dimple [um]", "front dimple [um]", "parachute", "steady change", "area drift",
                 "Hausdorff to finest [um]", "mean distance [um]", "factorisations", "GMRES iterations", "wall [s]"});
    for (const LadderRun& ladder : runs) {
      const CapsuleRun& r = ladder.run;
      const CellDiagnostics& end = r.history.back();
      table.add_row({r.set, std::to_string(r.cells_across), std::to_string(r.markers), std::to_string(r.unknowns),
                     std::to_string(r.steps), Table::scientific(r.time_step, 2), Table::fixed(end.u_cell * 1e3, 4),
                     Table::fixed(end.velocity_ratio(), 3),
                     Table::fixed(end.di_extents, 3), Table::fixed(end.rear_dimple * 1e6, 3),
                     Table::fixed(end.front_dimple * 1e6, 3), r.parachute ? "yes" : "no",
                     Table::scientific(r.steady_change, 2), Table::scientific(end.area_drift, 2),
                     Table::scientific(ladder.to_finest.hausdorff * 1e6, 2),
                     Table::scientific(ladder.to_finest.mean * 1e6, 2), std::to_string(r.factorisations),
                     std::to_string(r.krylov_iterations), Table::fixed(r.wall_time, 1)});
      nlohmann::json j;
      j["set"] = r.set;
      j["cells_across"] = r.cells_across;
      j["markers"] = r.markers;
      j["unknowns"] = r.unknowns;
      j["steps"] = r.steps;
      j["viscosity_ratio"] = r.viscosity_ratio;
      j["factorisations"] = r.factorisations;
      j["gmres_iterations"] = r.krylov_iterations;
      j["time_step_s"] = r.time_step;
      j["wall_time_s"] = r.wall_time;
      j["u_cell_m_per_s"] = end.u_cell;
      j["u_mean_m_per_s"] = end.u_mean;
      j["velocity_ratio"] = end.velocity_ratio();
      j["centroid_m"] = {end.centroid_x, end.centroid_y};
      j["di_extents"] = end.di_extents;
      j["di_axes"] = end.di_axes;
      j["rear_dimple_m"] = end.rear_dimple;
      j["front_dimple_m"] = end.front_dimple;
      j["parachute"] = r.parachute;
      j["steady_change"] = r.steady_change;
      j["max_area_drift"] = r.max_area_drift;
      j["max_perimeter_drift"] = r.max_perimeter_drift;
      j["to_finest"] = {{"hausdorff_m", ladder.to_finest.hausdorff}, {"mean_m", ladder.to_finest.mean},
                        {"area_difference", ladder.to_finest.area_difference},
                        {"di_extents_difference", ladder.to_finest.di_extents_difference}};
      summary["runs"].push_back(j);
    }
    summary["checks"] = checks_json(checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    write_checks(out, checks);
    out.write_table("capsule", table, name() + ": the immersed-boundary capsule at its end time on each mesh");
    std::cout << table.text() << "\nresults in " << out.root() << ": summary.json, results.h5, tables/, vtk/\n";
  }
};

}  // namespace

std::unique_ptr<Study> make_capsule_reference_study() { return std::make_unique<CapsuleReferenceStudy>(); }

}  // namespace studies
