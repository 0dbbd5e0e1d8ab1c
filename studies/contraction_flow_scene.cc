#include "contraction_flow_scene.h"

#include <sstream>

#include "channel_parameters.h"
#include "input_error.h"
#include "sph/kernels.h"
#include "sph_numerics.h"

namespace studies {

void declare_contraction_flow_scene_parameters(ParameterSet& p) {
  declare_contraction_lengths(p);
  p.declare_real("density", "1e3", "kg/m^3", "rho0 of the fluid (plasma)", 0.0, false);
  p.declare_real("kinematic_viscosity", "1e-6", "m^2/s", "nu of the fluid", 0.0, false);
  p.declare_real("body_force", "100", "m/s^2",
                 "body force along x driving the flow from rest (100: 0.6 mm/s on the throat's centreline, Re 3e-3)",
                 0.0, false);
  // The throat holds the flow back: the pressure varies by about rho F L / 2 = 2.5 Pa along the
  // period, which c = 2 m/s keeps within 1e-3 of the density; the time step stays viscous.
  declare_sph_numerics_parameters(p, "2",
                                  "2 m/s holds the density within 1e-3 of rho0 against the pressure the throat "
                                  "builds up (about rho F L / 2); below 0.25 h / dt_visc it costs no steps");
}

ContractionFlowScene make_contraction_flow_scene(double spacing, const ParameterSet& p) {
  ContractionFlowScene scene;
  scene.spacing = spacing;
  scene.channel = contraction_geometry(p);
  require_spacing_fits(scene.channel, spacing, "throat_particles");
  const double rho0 = p.real("density"), nu = p.real("kinematic_viscosity");

  sph::Physics& physics = scene.physics;
  read_sph_numerics(p, spacing, physics);
  physics.reference_density = rho0;
  physics.body_force.x = p.real("body_force");
  scene.lubrication_velocity =
      1.5 * scene.channel.lubrication_flow_rate(physics.body_force.x, nu) / scene.channel.narrowest_width();
  physics.speed_limit = 20.0 * scene.lubrication_velocity;

  const double support = sph::support_factor(physics.kernel) * physics.smoothing_length;
  if (scene.channel.period < 2.0 * support * (1.0 - 1e-9)) {
    std::ostringstream m;
    m << "parameter 'throat_particles': at the spacing " << spacing << " m the period " << scene.channel.period
      << " m is shorter than twice the kernel support; allowed: spacing x smoothing_ratio such that the support is <= "
      << 0.5 * scene.channel.period << " m";
    throw InputError(m.str());
  }
  scene.fill = sph::fill_profiled_channel(scene.channel.profiled_channel(), spacing,
                                          sph::wall_rows_for_support(support, spacing), {rho0, nu * rho0});
  return scene;
}

}  // namespace studies
