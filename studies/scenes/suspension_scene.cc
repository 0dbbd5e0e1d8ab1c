#include "studies/scenes/suspension_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "studies/harness/input_error.h"
#include "studies/scenes/channel_parameters.h"

namespace studies {

void declare_suspension_scene_parameters(ParameterSet& p, bool quick) {
  declare_cell_scene_parameters(p, CellSceneKind::suspension, quick);
}

SuspensionScene make_suspension_scene(const std::string& set, const ParameterSet& p) {
  SuspensionScene scene;
  scene.set = set;
  const double spacing = p.real("spacing"), width = p.real("channel_width");
  try {
    scene.channel = coupling::ChannelGeometry::straight(width, p.real("channel_length"));
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("channel geometry: ") + e.what());
  }
  require_spacing_fits(scene.channel, spacing, "spacing");
  scene.plasma_density = p.real(set + ".plasma_density");
  scene.plasma_viscosity = p.real(set + ".plasma_viscosity");
  scene.physics = cell_physics(set, p);
  sph::Physics& physics = scene.physics;
  scene.fill = fill_cell_channel(scene.channel, physics, set, p);

  // The cells, placed without overlap at the hematocrit (studies/scenes/cell_placement.h).
  const coupling::EvansFungShape shape;
  PlacementRequest request;
  request.period = scene.channel.period;
  request.lower_wall = scene.channel.centre_y - 0.5 * width;
  request.upper_wall = scene.channel.centre_y + 0.5 * width;
  request.wall_gap = p.real("wall_gap") * spacing;
  request.cell_gap = p.real("cell_gap") * spacing;
  request.hematocrit = p.real("hematocrit");
  request.seed = static_cast<unsigned>(p.integer("seed"));
  request.membrane_points = cell_membrane_particles(p);
  try {
    scene.placement = place_cells(shape, request);
  } catch (const std::invalid_argument& e) {
    throw InputError("parameter 'hematocrit' = " + p.text("hematocrit") + " with 'channel_width' = " +
                     p.text("channel_width") + " m and 'channel_length' = " + p.text("channel_length") + " m: " +
                     e.what());
  }
  const sph::ProfiledChannel walls = scene.channel.profiled_channel();
  const sph::CellPhases phases = cell_phases(set, p);
  for (const PlacedCell& cell : scene.placement.cells) {
    try {
      sph::add_cell(scene.fill, walls, cell.contour, phases);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("parameters 'wall_gap' and 'cell_gap': the cells do not fit: ") + e.what());
    }
    const sph::MembraneLaws laws =
        cell_membrane_laws(set, p, cell.contour.perimeter() / double(cell.contour.size()), physics);
    scene.membranes.push_back(sph::make_membrane(cell.contour, laws));
  }
  sph::set_masses_from_number_density(scene.fill.particles, scene.fill.domain, physics.kernel,
                                      physics.smoothing_length);

  // The plasma alone at the same driving (docs/physics.md section 3): plane Poiseuille flow.
  const double nu = scene.plasma_viscosity / scene.plasma_density, force = physics.body_force.x;
  scene.plasma_velocity = force * width * width / (8.0 * nu);
  scene.plasma_flow_rate = force * width * width * width / (12.0 * nu);
  physics.speed_limit = 20.0 * scene.plasma_velocity;
  scene.groups = cell_groups(set, p, scene.membranes.front(), scene.plasma_velocity, width);
  return scene;
}

CellFreeLayer cell_free_layer(const std::vector<sph::Contour>& contours, double lower_wall, double upper_wall,
                              double period, int samples) {
  double lower_sum = 0.0, upper_sum = 0.0;
  int crossed = 0;
  for (int k = 0; k < samples; ++k) {
    const double x = (k + 0.5) * period / samples;
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (const sph::Contour& c : contours) {
      const std::size_t n = c.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        // The edge's periodic image that spans the line, if one does.
        const double x0 = c.x[i], x1 = c.x[j];
        const double shift = period * std::ceil((std::min(x0, x1) - x) / period);
        const double a = x0 - shift, b = x1 - shift;  // min(a, b) in (x - period, x]
        if (std::max(a, b) < x || a == b) continue;
        const double y = c.y[i] + (x - a) / (b - a) * (c.y[j] - c.y[i]);
        lowest = std::min(lowest, y);
        highest = std::max(highest, y);
      }
    }
    if (lowest > highest) continue;  // no cell crosses this line
    lower_sum += lowest - lower_wall;
    upper_sum += upper_wall - highest;
    ++crossed;
  }
  if (crossed == 0) return {std::nan(""), std::nan("")};
  return {lower_sum / crossed, upper_sum / crossed};
}

SuspensionDiagnostics diagnose_suspension(const sph::Simulation& simulation, const SuspensionScene& scene) {
  SuspensionDiagnostics d;
  d.time = simulation.time();
  const std::size_t cells = simulation.cells();
  const FlowMeans means = flow_means(simulation.particles(), cells);
  const double width = scene.channel.narrowest_width(), period = scene.channel.period;
  d.flow_rate = width * means.u_mean;
  d.relative_viscosity = scene.plasma_flow_rate / d.flow_rate;
  std::vector<sph::Contour> contours;
  double area = 0.0, cell_flux = 0.0;
  for (std::size_t c = 0; c < cells; ++c) {
    contours.push_back(simulation.membrane_contour(c));
    const double a = contours.back().area(), l = contours.back().perimeter();
    area += a;
    cell_flux += a * means.u_cell[c];
    d.max_area_drift = std::max(d.max_area_drift, std::abs(a / scene.membranes[c].rest_area - 1.0));
    d.max_perimeter_drift = std::max(d.max_perimeter_drift, std::abs(l / scene.membranes[c].rest_perimeter - 1.0));
    d.leaked += sph::leaked_particles(simulation.particles(), contours.back(), simulation.domain(),
                                      static_cast<std::int32_t>(c)).count;
    d.self_crossings += contours.back().self_intersects() ? 1 : 0;
  }
  d.tube_hematocrit = area / (width * period);
  d.discharge_hematocrit = cell_flux / period / d.flow_rate;
  const double lower = scene.channel.centre_y - 0.5 * width;
  const CellFreeLayer layer =
      cell_free_layer(contours, lower, lower + width, period, static_cast<int>(std::lround(period / scene.fill.spacing_x)));
  d.cell_free_layer_lower = layer.lower;
  d.cell_free_layer_upper = layer.upper;
  d.cell_free_layer = 0.5 * (layer.lower + layer.upper);
  return d;
}

}  // namespace studies
