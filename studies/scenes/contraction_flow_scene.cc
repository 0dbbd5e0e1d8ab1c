#include "studies/scenes/contraction_flow_scene.h"

#include <array>
#include <cmath>
#include <sstream>

#include "studies/scenes/channel_parameters.h"
#include "studies/harness/input_error.h"
#include "studies/harness/memory.h"
#include "sph/kernels.h"
#include "studies/scenes/sph_numerics.h"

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
  {
    std::ostringstream what;
    what << "parameter 'throat_particles': the contraction's channel at the spacing " << spacing << " m";
    require_memory_for(sph::profiled_channel_lattice_points(scene.channel.profiled_channel(), spacing,
                                                           sph::wall_rows_for_support(support, spacing)),
                       fluid_bytes_per_particle, what.str());
  }
  scene.fill = sph::fill_profiled_channel(scene.channel.profiled_channel(), spacing,
                                          sph::wall_rows_for_support(support, spacing), {rho0, nu * rho0});
  // Along the tapers the lattice is cut by the walls: masses m_i = rho0 / sigma_i (Hu & Adams
  // 2006) start every fluid particle at exactly rho0, where the lattice masses rho0 dx^2 would
  // start it at the kernel's lattice sum (off by up to 1% for Wendland C2 at h = dx) and the
  // equation of state would turn that into pressures far above the flow's.
  sph::set_masses_from_number_density(scene.fill.particles, scene.fill.domain, physics.kernel,
                                      physics.smoothing_length);
  return scene;
}

reference_fem::ChannelFlowParameters contraction_flow_reference(const coupling::ChannelGeometry& channel,
                                                                const ParameterSet& p, int degree, int refinements,
                                                                int corner_refinements) {
  reference_fem::ChannelFlowParameters f;
  f.channel = channel;
  f.density = p.real("density");
  f.kinematic_viscosity = p.real("kinematic_viscosity");
  f.body_force = p.real("body_force");
  f.degree = degree;
  f.refinements = refinements;
  f.corner_refinements = corner_refinements;
  return f;
}

double throat_centre_velocity(const reference_fem::ChannelFlow& flow, const coupling::ChannelGeometry& channel) {
  return std::abs(flow.evaluate({{{0.5 * channel.period, channel.centre_y}}})[0].u);
}

FieldComparison compare_with_fem(const sph::Simulation& simulation, const reference_fem::ChannelFlow& flow,
                                 double reference_velocity) {
  FieldComparison c;
  const sph::Particles& particles = simulation.particles();
  std::vector<std::array<double, 2>> points;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] != sph::Kind::fluid) continue;
    c.particle.push_back(i);
    points.push_back({{particles.x[i], particles.y[i]}});
    c.x.push_back(particles.x[i]);
    c.y.push_back(particles.y[i]);
    c.u.push_back(particles.vx[i]);
    c.v.push_back(particles.vy[i]);
    c.volume.push_back(particles.m[i] / particles.rho[i]);
  }
  for (const reference_fem::PointValue& value : flow.evaluate(points)) {
    c.u_fem.push_back(value.u);
    c.v_fem.push_back(value.v);
  }
  c.errors = coupling::relative_vector_errors(c.u, c.v, c.u_fem, c.v_fem, c.volume, reference_velocity);
  return c;
}

}  // namespace studies

namespace studies {

ContractionChecks contraction_checks(int full_finest, int quick_finest) {
  auto at = [](int n) { return number(2e-2 * 10.0 / double(n)); };
  const std::string reference = "deal.II Taylor-Hood Q2/Q1 steady Navier-Stokes on the same channel";
  const std::string ladder = ", at the ladder's finest, " + std::to_string(full_finest) + " across the throat (quick: " +
                             std::to_string(quick_finest) + "), by the first-order factor 10/n";
  return {{"field_L2", "L2 error of every fluid particle's velocity / U_throat, at the finest resolution", "",
           BoundKind::at_most, at(full_finest), at(quick_finest), reference,
           "SPH within 2% of the mesh at 0.5 um (10 particles across the 5 um throat), the acceptance of SPH against "
           "the mesh in the contraction" + ladder},
          {"profile_L2", "L2 error of the velocity profile across each section / U_throat, at the finest resolution", "",
           BoundKind::at_most, at(full_finest), at(quick_finest), reference, "the field's acceptance, 2% at 0.5 um" + ladder},
          {"flow_rate", "|Q_SPH - Q_FE| / Q_FE of the mean flux over the period, at the finest resolution", "",
           BoundKind::at_most, at(full_finest), at(quick_finest), reference,
           "SPH within 2% of the mesh's flow rate at 0.5 um" + ladder}};
}

}  // namespace studies
