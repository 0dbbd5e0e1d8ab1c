#include "studies/scenes/suspension_scene.h"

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

}  // namespace studies
