#include "studies/scenes/capsule_run.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "studies/scenes/cell_run.h"
#include "coupling/red_cell_shape.h"
#include "sph/membrane.h"
#include "studies/harness/vtk_snapshot.h"

namespace studies {

const char* const capsule_differences =
    "no area penalty (incompressible flow); the spring constant E_s / l0 at the markers' rest spacing; the "
    "viscosity jump smoothed over a band of the mesh cells around the membrane; the body force rho_plasma F on "
    "all the fluid; Stokes flow (no inertia)";

coupling::CapsuleParameters capsule_parameters(const ParameterSet& p, const CellScene& scene, int cells_across,
                                                    double marker_spacing_ratio, double viscosity_band) {
  coupling::CapsuleParameters c;
  const coupling::ChannelGeometry& channel = scene.channel;
  c.period = channel.period;
  c.width = channel.narrowest_width();
  c.y_min = channel.lower_wall(0.0);
  c.viscosity = scene.plasma_viscosity;
  c.viscosity_ratio = scene.groups.viscosity_ratio;
  c.viscosity_band = viscosity_band;
  c.body_force_density = scene.plasma_density * scene.physics.body_force.x;
  c.cells_across = cells_across;
  const coupling::EvansFungShape shape;
  const double spacing = marker_spacing_ratio * c.width / cells_across;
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

CapsuleRun run_capsule(const coupling::CapsuleParameters& parameters, const CellScene& scene, double end_time,
                       double diagnostics_interval, const std::vector<double>& snapshot_times,
                       const OutputDirectory& out, Progress& progress, double work) {
  CapsuleRun run;
  run.set = scene.set;
  run.cells_across = parameters.cells_across;
  run.markers = parameters.rest.size();
  run.viscosity_ratio = parameters.viscosity_ratio;
  const auto start = std::chrono::steady_clock::now();
  coupling::ImmersedCapsule capsule(parameters);
  run.unknowns = capsule.unknowns();
  run.time_step = capsule.time_step();
  const double rest_area = parameters.rest.area(), rest_perimeter = parameters.rest.perimeter();
  // U_cell, the markers' mean velocity, and U_mean of the same run, the flow rate through the
  // cross-section half a period from the cell (midpoint rule, 200 points; the flow is
  // incompressible, so any section gives it) over W: both from one solve.
  auto diagnose = [&] {
    const sph::Contour& markers = capsule.contour();
    CellDiagnostics d = shape_diagnostics(markers, rest_area, rest_perimeter);
    d.time = capsule.time();
    d.max_strain = d.bending_measure = std::numeric_limits<double>::quiet_NaN();
    constexpr int section = 200;
    std::vector<std::array<double, 2>> points;
    for (std::size_t k = 0; k < markers.size(); ++k) points.push_back({markers.x[k], markers.y[k]});
    for (int k = 0; k < section; ++k)
      points.push_back({d.centroid_x + 0.5 * parameters.period,
                        parameters.y_min + parameters.width * (k + 0.5) / section});
    const auto u = capsule.velocity_at(points);
    for (std::size_t k = 0; k < markers.size(); ++k) d.u_cell += u[k][0], d.v_cell += u[k][1];
    d.u_cell /= double(markers.size());
    d.v_cell /= double(markers.size());
    for (std::size_t k = markers.size(); k < u.size(); ++k) d.u_mean += u[k][0];
    d.u_mean /= double(section);
    return d;
  };
  const std::string tag = run.set + "_c" + std::to_string(run.cells_across);
  const std::string what = run.set + " set, capsule, " + std::to_string(run.cells_across) + " cells across";
  // The membrane with its point data: the markers' velocities, their strains against the rest
  // shape's edges (the capsule's own membrane, sph::make_membrane), their indices.
  MembraneSnapshot membrane;
  membrane.rest_length = sph::make_membrane(parameters.rest, parameters.laws).rest_length;
  for (std::size_t k = 0; k < parameters.rest.size(); ++k) membrane.id.push_back(long(k));
  PvdCollection pvd(out.file("vtk/" + tag + ".pvd"));
  auto write_snapshot = [&](const std::string& file) {
    membrane.contour = capsule.contour();
    membrane.velocity = capsule.marker_velocities();
    write_membrane_snapshot(out.file("vtk/" + file), membrane, capsule.time());
    pvd.add(capsule.time(), file);
  };
  run.history.push_back(diagnose());
  write_snapshot(tag + "_initial.vtp");
  double done = 0.0;
  for (double stop : cell_run_stops(end_time, diagnostics_interval, snapshot_times)) {
    capsule.advance_to(stop);
    const CellDiagnostics d = diagnose();
    run.history.push_back(d);
    for (double t : snapshot_times)
      if (std::abs(t - stop) <= 1e-12 * end_time) {
        const std::string file = tag + "_t" + std::to_string(run.contours.size()) + ".vtp";
        write_snapshot(file);
        run.at_snapshots.push_back(d);
        run.contours.push_back(capsule.contour());
      }
    progress.advance(work * stop / end_time - done, what);
    done = work * stop / end_time;
  }
  run.steps = capsule.steps();
  run.factorisations = capsule.factorisations();
  run.krylov_iterations = capsule.krylov_iterations();
  run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const CellDiagnostics& last = run.history.back();
  const CellDiagnostics* earlier = &run.history.front();
  for (const CellDiagnostics& d : run.history) {
    if (d.time <= 0.8 * last.time * (1.0 + 1e-12)) earlier = &d;
    run.max_area_drift = std::max(run.max_area_drift, std::abs(d.area_drift));
    run.max_perimeter_drift = std::max(run.max_perimeter_drift, std::abs(d.perimeter_drift));
  }
  run.steady_change = std::abs(last.u_cell - earlier->u_cell) / std::abs(last.u_cell);
  run.parachute = is_parachute(last);
  return run;
}

void write_capsule_run(Hdf5File& h5, const std::string& group, const CapsuleRun& run) {
  write_cell_diagnostics(h5, group, run.history);
  for (std::size_t k = 0; k < run.contours.size(); ++k) {
    const std::string snapshot = group + "/t" + std::to_string(k);
    h5.write(snapshot, "x", run.contours[k].x);
    h5.write(snapshot, "y", run.contours[k].y);
    h5.attribute(snapshot, "time_s", run.at_snapshots[k].time);
  }
  h5.attribute(group, "cells_across", double(run.cells_across));
  h5.attribute(group, "markers", double(run.markers));
  h5.attribute(group, "viscosity_ratio", run.viscosity_ratio);
}

}  // namespace studies
