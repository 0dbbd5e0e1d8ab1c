// Study `cell-shape` (docs/physics.md section 5): the parachute scene's cell by SPH at
// several spacings against the mesh-based reference, the finite-element immersed-boundary capsule
// of the same cell in the same channel (studies/scenes/capsule_run.h), and against the finest SPH run. At
// every snapshot time both contours are taken from the same start, and compared centred on the
// reference's centroid (symmetric Hausdorff and mean distance, coupling/shape_distance.h: the
// shape, not the place); the place is compared apart, as the centroid's distance along the flow,
// and so are the velocity and the deformation index. Its checks: the finest SPH contour within one
// spacing of the capsule's, closer at each finer spacing, and U_cell / U_mean the capsule's.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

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

// One SPH contour against the capsule's and the finest SPH run's at one snapshot time.
struct ShapeComparison {
  double time = 0.0;
  coupling::ShapeDistance to_capsule, to_finest;
  double centroid_x_difference = 0.0;  // x_c(SPH) - x_c(capsule), m
  double u_cell = 0.0, u_cell_capsule = 0.0, u_mean = 0.0, u_mean_capsule = 0.0, di = 0.0, di_capsule = 0.0;
};

const std::string capsule_reference = "the finite-element immersed-boundary capsule of the same cell (deal.II)";
const CheckDefinition distance_check{
    "distance_to_capsule", "Hausdorff distance of the finest SPH contour to the capsule's at the end, in spacings", "",
    BoundKind::at_most, "1", "1", capsule_reference,
    "a contour of particles one spacing apart is known to a spacing: within one, the SPH shape is the capsule's"};
const CheckDefinition closer_check{
    "closer_at_finer", "Hausdorff distance to the capsule at the end, at a spacing over at the next coarser one", "",
    BoundKind::at_most, "1", "1", capsule_reference,
    "the SPH shape converges towards the capsule's: a finer spacing is closer"};
const CheckDefinition speed_check{
    "velocity_ratio_to_capsule", "|(U_cell / U_mean) / the capsule's - 1| at the end, at every spacing", "",
    BoundKind::at_most, "0.05", "0.05", capsule_reference,
    "twice the capsule's own mesh error in U_cell (2.5% between 10 and 20 cells across); U_cell / U_mean compares "
    "the cells in their own channels' flow"};

class CellShapeStudy : public Study {
 public:
  std::string name() const override { return "cell-shape"; }
  std::string summary() const override {
    return "the parachute contour by SPH at several spacings against the deal.II immersed-boundary capsule and the "
           "finest SPH run, physiological set";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::parachute, quick);
    p.set_default("parameter_sets", "physiological");
    use_implicit_viscosity_by_default(p);
    p.declare_real_list("spacings", quick ? "0.625e-6,1e-6" : "0.4e-6,0.5e-6,1e-6", "m",
                        "the SPH spacings, increasing: one run each (`spacing` is not used); the first is the finest",
                        0.0, false);
    p.declare_integer("capsule_cells_across", quick ? "8" : "20",
                      "the capsule's mesh: square cells, this many across the channel (capsule-reference measures "
                      "its own mesh error)",
                      2, 400);
    p.declare_real("marker_spacing_ratio", "0.5", "", "the capsule markers' rest spacing over its mesh spacing",
                   0.05, false, 1.0, true);
    p.declare_real("viscosity_band", "1", "mesh cells",
                   "half width of the band over which the capsule's viscosity goes from the plasma's to the "
                   "cytoplasm's",
                   0.5, true, 4.0, true);
    declare_cell_run_parameters(p, quick ? "0.005" : "0.05", quick ? "0.0025,0.005" : "0.01,0.02,0.03,0.04,0.05",
                                quick ? "5e-4" : "1e-3");
    p.set_default("snapshots", "false");  // the contours are kept (vtk/*_membrane.pvd, results.h5)
    declare_cell_checks(p, quick);
    for (const CheckDefinition* d : {&distance_check, &closer_check, &speed_check}) declare_check(p, *d, quick);
  }

  void validate(const ParameterSet& p) const override {
    const CellRunOptions options = cell_run_options(p, "check");
    if (std::abs(options.snapshot_times.back() - options.end_time) > 1e-12 * options.end_time)
      throw InputError("parameter 'snapshot_times': the last, " + number(options.snapshot_times.back()) +
                       " s, must be the end time " + number(options.end_time) + " s (the final shapes are compared)");
    const std::vector<double> spacings = p.real_list("spacings");
    if (spacings.size() < 2)
      throw InputError("parameter 'spacings' = '" + p.text("spacings") +
                       "': allowed: at least two spacings (the finest is a reference)");
    for (const std::string& set : chosen_parameter_sets(p)) {
      for (double dx : spacings)
        estimated_work(make_cell_scene(CellSceneKind::parachute, set, at_spacing(p, dx)), options.end_time,
                       set + " set, spacing " + number(dx) + " m");
      const CellScene scene = make_cell_scene(CellSceneKind::parachute, set, p);
      try {
        capsule(p, scene).check();
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string(e.what()) + " (" + set + " set, the capsule)");
      }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<std::string> sets = chosen_parameter_sets(p);
    const std::vector<double> spacings = p.real_list("spacings");
    const CellRunOptions options = cell_run_options(p, "check");

    // The SPH runs, every spacing of every set.
    std::vector<PlannedCellRun> plan;
    for (const std::string& set : sets)
      for (double dx : spacings) {
        CellScene scene = make_cell_scene(CellSceneKind::parachute, set, at_spacing(p, dx));
        const double work = estimated_work(scene, options.end_time, set);
        plan.push_back({std::move(scene), cell_run_options(p, tag(set, dx)), work});
      }
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<CellRunResult> runs = run_cell_scenes(std::move(plan), checkpoints, out, context, name());

    // The capsule of each set.
    const int n = int(p.integer("capsule_cells_across"));
    Progress progress(double(sets.size()), name() + " (capsule)");
    std::vector<CapsuleRun> capsules;
    for (const std::string& set : sets) {
      const CellScene scene = make_cell_scene(CellSceneKind::parachute, set, p);
      capsules.push_back(run_capsule(capsule(p, scene), scene, options.end_time, options.diagnostics_interval,
                                     options.snapshot_times, out, progress, 1.0));
    }
    progress.finish();

    // Every SPH contour against the capsule's and the finest run's, at every snapshot time.
    std::vector<std::vector<ShapeComparison>> comparisons(runs.size());
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const CellRunResult& finest = runs[s * spacings.size()];
      const CapsuleRun& reference = capsules[s];
      for (std::size_t k = 0; k < spacings.size(); ++k) {
        const std::size_t r = s * spacings.size() + k;
        for (std::size_t t = 0; t < runs[r].contours.size(); ++t)
          comparisons[r].push_back(compare(runs[r], finest, reference, t));
      }
    }

    Verdict verdict(p, name());
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const double capsule_ratio = capsules[s].history.back().velocity_ratio();
      for (std::size_t k = 0; k < spacings.size(); ++k) {
        const std::size_t r = s * spacings.size() + k;
        check_cell_run(verdict, runs[r]);
        const double hausdorff = comparisons[r].back().to_capsule.hausdorff;
        if (k == 0) verdict.add(distance_check, runs[r].tag, hausdorff / spacings[k]);
        if (k + 1 < spacings.size())
          verdict.add(closer_check, runs[r].tag + " / " + runs[r + 1].tag,
                      hausdorff / comparisons[r + 1].back().to_capsule.hausdorff);
        verdict.add(speed_check, runs[r].tag, std::abs(runs[r].history.back().velocity_ratio() / capsule_ratio - 1.0));
      }
    }
    const std::vector<Check> checks = verdict.checks();
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const CellRunResult& r : runs) write_cell_run(h5, r);
    for (const CapsuleRun& c : capsules) write_capsule_run(h5, "capsule/" + c.set + "_c" + std::to_string(n), c);
    for (std::size_t r = 0; r < runs.size(); ++r)
      write_comparison(h5, runs[r], spacings[r % spacings.size()], comparisons[r]);
    write_checks(h5, checks);
    h5.close();
    write_summary(out, p, context, spacings, runs, capsules, comparisons, checks);
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }  // the SPH runs; the capsule runs again

 private:
  static ParameterSet at_spacing(const ParameterSet& p, double dx) {
    ParameterSet q = p;
    q.set("spacing", number(dx));
    return q;
  }

  static std::string tag(const std::string& set, double dx) {
    return set + "_dx" + std::to_string(std::lround(dx * 1e9)) + "nm";
  }

  static coupling::CapsuleParameters capsule(const ParameterSet& p, const CellScene& scene) {
    return capsule_parameters(p, scene, int(p.integer("capsule_cells_across")), p.real("marker_spacing_ratio"),
                              p.real("viscosity_band"));
  }

  static ShapeComparison compare(const CellRunResult& run, const CellRunResult& finest, const CapsuleRun& capsule,
                                 std::size_t t) {
    ShapeComparison c;
    const CellDiagnostics& d = run.at_snapshots[t];
    const CellDiagnostics& reference = capsule.at_snapshots[t];
    c.time = d.time;
    double cx = 0.0, cy = 0.0;
    capsule.contours[t].centroid(cx, cy);
    c.to_capsule = coupling::compare_shapes(coupling::centred(run.contours[t], cx, cy), capsule.contours[t]);
    finest.contours[t].centroid(cx, cy);
    c.to_finest = coupling::compare_shapes(coupling::centred(run.contours[t], cx, cy), finest.contours[t]);
    c.centroid_x_difference = d.centroid_x - reference.centroid_x;
    c.u_cell = d.u_cell;
    c.u_cell_capsule = reference.u_cell;
    c.u_mean = d.u_mean;
    c.u_mean_capsule = reference.u_mean;
    c.di = d.di_extents;
    c.di_capsule = reference.di_extents;
    return c;
  }

  static void write_comparison(Hdf5File& h5, const CellRunResult& run, double spacing,
                               const std::vector<ShapeComparison>& cs) {
    const std::string group = "comparison/" + run.tag;
    std::vector<double> t, hc, mc, hf, mf, dx, di, dic;
    for (const ShapeComparison& c : cs) {
      t.push_back(c.time);
      hc.push_back(c.to_capsule.hausdorff);
      mc.push_back(c.to_capsule.mean);
      hf.push_back(c.to_finest.hausdorff);
      mf.push_back(c.to_finest.mean);
      dx.push_back(c.centroid_x_difference);
      di.push_back(c.di);
      dic.push_back(c.di_capsule);
    }
    h5.write(group, "time", t);
    h5.write(group, "hausdorff_to_capsule", hc);
    h5.write(group, "mean_distance_to_capsule", mc);
    h5.write(group, "hausdorff_to_finest", hf);
    h5.write(group, "mean_distance_to_finest", mf);
    h5.write(group, "centroid_x_difference", dx);
    h5.write(group, "di_extents", di);
    h5.write(group, "di_extents_capsule", dic);
    h5.attribute(group, "spacing_m", spacing);
  }

  void write_summary(const OutputDirectory& out, const ParameterSet& p, const RunContext& context,
                     const std::vector<double>& spacings, const std::vector<CellRunResult>& runs,
                     const std::vector<CapsuleRun>& capsules,
                     const std::vector<std::vector<ShapeComparison>>& comparisons,
                     const std::vector<Check>& checks) const {
    nlohmann::json summary = summary_head(*this, p, context);
    summary["reference"] =
        "the finite-element immersed-boundary capsule of the same cell (deal.II, Stokes, studies/scenes/capsule_run.h) at "
        "the same times from the same start, and the finest SPH run; contours compared centred on the reference's "
        "centroid";
    summary["capsule_differs_from_the_sph_scene"] = capsule_differences;
    summary["checks"] = checks_json(checks);
    Table table({"set", "spacing [um]", "t [s]", "Hausdorff to capsule [um]", "mean distance [um]",
                 "x_c - x_c(capsule) [um]", "U_cell [mm/s]", "U_cell capsule [mm/s]", "U_mean [mm/s]",
                 "U_mean capsule [mm/s]", "DI", "DI capsule",
                 "Hausdorff to finest [um]"});
    for (std::size_t s = 0; s < capsules.size(); ++s) {
      nlohmann::json set;
      set["set"] = capsules[s].set;
      const CapsuleRun& c = capsules[s];
      set["capsule"] = {{"cells_across", c.cells_across}, {"markers", c.markers}, {"unknowns", c.unknowns},
                        {"steps", c.steps}, {"viscosity_ratio", c.viscosity_ratio},
                        {"factorisations", c.factorisations}, {"gmres_iterations", c.krylov_iterations},
                        {"wall_time_s", c.wall_time}, {"u_cell_m_per_s", c.history.back().u_cell},
                        {"u_mean_m_per_s", c.history.back().u_mean},
                        {"velocity_ratio", c.history.back().velocity_ratio()},
                        {"di_extents", c.history.back().di_extents}, {"parachute", c.parachute},
                        {"steady_change", c.steady_change}, {"max_area_drift", c.max_area_drift},
                        {"max_perimeter_drift", c.max_perimeter_drift}};
      for (std::size_t k = 0; k < spacings.size(); ++k) {
        const std::size_t r = s * spacings.size() + k;
        const CellRunResult& run = runs[r];
        for (const ShapeComparison& cmp : comparisons[r])
          table.add_row({run.set, Table::fixed(spacings[k] * 1e6, 3), Table::fixed(cmp.time, 4),
                         Table::fixed(cmp.to_capsule.hausdorff * 1e6, 3), Table::fixed(cmp.to_capsule.mean * 1e6, 3),
                         Table::fixed(cmp.centroid_x_difference * 1e6, 3), Table::fixed(cmp.u_cell * 1e3, 4),
                         Table::fixed(cmp.u_cell_capsule * 1e3, 4), Table::fixed(cmp.u_mean * 1e3, 4),
                         Table::fixed(cmp.u_mean_capsule * 1e3, 4), Table::fixed(cmp.di, 3),
                         Table::fixed(cmp.di_capsule, 3), Table::fixed(cmp.to_finest.hausdorff * 1e6, 3)});
        const ShapeComparison& end = comparisons[r].back();
        nlohmann::json j = cell_run_json(run);
        j["spacing_m"] = spacings[k];
        j["to_capsule"] = {{"hausdorff_m", end.to_capsule.hausdorff}, {"mean_m", end.to_capsule.mean},
                           {"area_difference", end.to_capsule.area_difference},
                           {"di_extents_difference", end.to_capsule.di_extents_difference},
                           {"centroid_x_difference_m", end.centroid_x_difference},
                           {"u_cell_relative_difference", end.u_cell / end.u_cell_capsule - 1.0},
                           {"u_mean_relative_difference", end.u_mean / end.u_mean_capsule - 1.0}};
        j["to_finest"] = {{"hausdorff_m", end.to_finest.hausdorff}, {"mean_m", end.to_finest.mean}};
        j["hausdorff_to_capsule_in_spacings"] = end.to_capsule.hausdorff / spacings[k];
        set["runs"].push_back(j);
      }
      summary["sets"].push_back(set);
    }
    summary["units"] = {{"hausdorff_m", "m"}, {"u_cell_m_per_s", "m/s"}, {"time_s", "s"}};
    out.write_text("summary.json", summary.dump(2) + "\n");
    out.write_table("comparison", table,
                    name() + ": SPH contours against the immersed-boundary capsule's (centred) and the finest run's");
    const Table outcome = cell_outcome_table(runs);
    out.write_table("outcome", outcome, name() + ": drifts, leaks, steady state, shape and cost of each SPH run");
    write_checks(out, checks);
    std::cout << table.text() << "\n" << outcome.text() << "\nresults in " << out.root()
              << ": summary.json, results.h5, tables/, vtk/\n";
  }
};

}  // namespace

std::unique_ptr<Study> make_cell_shape_study() { return std::make_unique<CellShapeStudy>(); }

}  // namespace studies
