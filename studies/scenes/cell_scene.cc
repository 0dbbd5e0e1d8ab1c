#include "studies/scenes/cell_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "studies/scenes/channel_parameters.h"
#include "studies/harness/input_error.h"
#include "studies/harness/memory.h"
#include "studies/scenes/sph_numerics.h"
#include "sph/kernels.h"

namespace studies {

std::string to_string(CellSceneKind kind) {
  switch (kind) {
    case CellSceneKind::parachute: return "parachute";
    case CellSceneKind::contraction: return "contraction";
    case CellSceneKind::suspension: return "suspension";
  }
  return "?";
}

const std::vector<std::string>& cell_parameter_sets() {
  static const std::vector<std::string> sets{"thesis", "physiological"};
  return sets;
}

namespace {

// The parameters that differ between the two sets, with the thesis's and the physiological
// defaults (docs/physics.md section 3). The thesis gives no driving force: both sets are driven to a
// centreline velocity of about 1 mm/s without the cell (capillary flow speeds; Re about 0.01).
struct SetDefault {
  const char* name;
  const char* thesis;
  const char* physiological;
  const char* unit;
  const char* meaning;
};
const SetDefault set_defaults[] = {
    {"plasma_density", "1e3", "1.025e3", "kg/m^3", "density of the plasma (outside fluid)"},
    {"plasma_viscosity", "1e-3", "1.2e-3", "Pa s", "dynamic viscosity of the plasma"},
    {"density_ratio", "1", "1.05", "", "cytoplasm over plasma density (thesis figs. 4-12/4-13: 0.7, 1, 1.5)"},
    {"viscosity_ratio", "1", "5", "", "cytoplasm over plasma viscosity lambda (thesis figs. 4-14/4-15)"},
    {"membrane_modulus", "4e-3", "5e-6", "N/m",
     "2D elastic modulus E_s = k l0 of the membrane springs (thesis: k = 8e3 N/m^2 at l0 = 0.5 um; "
     "physiological shear modulus about 5e-6 N/m, Lim et al. 2008)"},
    {"bending_modulus", "2e-19", "2e-19", "J", "bending modulus kb (0: off; the thesis has none)"},
    {"area_modulus", "2e4", "2e4", "N/m^2",
     "area penalty kA, E_A = kA (A - A0)^2 / (2 A0): the pressure jump per relative area change (0: off; "
     "the thesis has none)"},
    {"perimeter_modulus", "0", "3e-3", "N/m",
     "perimeter penalty kL, E_L = kL (L - L0)^2 / (2 L0) (0: off, as in the thesis; the thesis set's contraction "
     "keeps 1e-2 N/m, without which its springs stretch 1.2% in the throat; physiologically the bilayer keeps "
     "its length: 600 E_s holds the drift below 1% in the parachute and the contraction)"},
    {"body_force", "80", "96", "m/s^2",
     "body force along x driving the flow (not given by the thesis; parachute: F W^2 / (8 nu) = 1 mm/s in the "
     "10 um channel for both sets; contraction: docs/physics.md section 3)"},
};

std::string set_name(const std::string& set, const std::string& name) { return set + "." + name; }

void refuse(const std::string& parameter, const std::string& what) {
  throw InputError("parameter '" + parameter + (what.rfind("=", 0) == 0 ? "' " : "': ") + what);
}

}  // namespace

void use_implicit_viscosity_by_default(ParameterSet& p) {
  p.set_default("viscous_integration", "crank_nicolson");
  p.set_default("membrane_time_step_factor", "4");
}

void declare_cell_scene_parameters(ParameterSet& p, CellSceneKind kind, bool quick) {
  const bool straight = kind != CellSceneKind::contraction, one_cell = kind != CellSceneKind::suspension;
  p.declare_text("parameter_sets", "thesis,physiological",
                 "which parameter sets to run, comma-separated: thesis, physiological");
  // Geometry (docs/physics.md section 3; um in the thesis).
  if (straight) {
    p.declare_real("channel_width", one_cell ? "10e-6" : "20e-6", "m", "width W of the straight channel", 0.0, false);
    p.declare_real("channel_length", one_cell ? "40e-6" : "100e-6", "m", "periodic length L of the channel", 0.0,
                   false);
  } else {
    declare_contraction_lengths(p);
  }
  if (one_cell) {
    p.declare_real("cell_x", straight ? "5e-6" : "2.5e-6", "m", "initial centroid's distance from the inlet x = 0",
                   0.0, true);
    p.declare_real_unbounded("cell_y_offset", "0", "m", "initial centroid's offset from the channel's centreline");
    p.declare_real("cell_angle", "90", "deg", "angle of the cell's long axis from the flow direction", -180.0, true,
                   180.0, true);
  } else {
    p.declare_real("hematocrit", "0.3", "",
                   "the cells' area over the channel's (2D hematocrit); the whole number of cells nearest it", 0.0,
                   false, 1.0, false);
    p.declare_integer("seed", "1", "seed of the cells' random slots, turns and places", 0, 2147483647);
    p.declare_real("wall_gap", "1", "", "least distance of a membrane to a wall at the start, in spacings", 1.0,
                   true, 10.0, true);
    p.declare_real("cell_gap", "1", "", "least distance between two membranes at the start, in spacings", 0.7,
                   true, 10.0, true);
  }
  // Discretisation and numerics.
  p.declare_real("spacing", quick ? "1e-6" : "0.5e-6", "m", "particle spacing dx (thesis: 0.5 um)", 0.0, false);
  p.declare_integer("membrane_particles", "0",
                    "membrane particles (0: the perimeter over the spacing; at least 16 otherwise)", 0, 100000);
  p.declare_choice("kernel", "quintic_spline", "smoothing kernel", sph::kernel_type_names());
  p.declare_real("smoothing_ratio", "1.0", "", "smoothing length over particle spacing, h / dx", 0.5, true, 4.0, true);
  p.declare_choice("wall_model", "adami",
                   "wall boundary model (docs/physics.md section 1; Adami: the Morris and dummy walls sum their own "
                   "density, which the outer rows lack, and pull on the fluid at rest with the relative equation of state)",
                   sph::wall_model_names());
  p.declare_choice("density_form", "number_density",
                   "continuity / density form (number density: Hu & Adams 2006, for phases of different density; "
                   "number_density_continuity: the number density by its rate, which takes riemann_dissipation = "
                   "density against the pressure noise of the particles the cell disorders, docs/verification/sph-against-the-mesh.md)",
                   sph::density_form_names());
  p.declare_choice("viscosity_form", "morris", "viscous term", sph::viscosity_form_names());
  p.declare_choice("interface_viscosity", "harmonic",
                   "pair viscosity across phases: harmonic 2 mu_i mu_j / (mu_i + mu_j) or arithmetic mean",
                   sph::interface_viscosity_names());
  p.declare_real("sound_speed", "0.5", "m/s",
                 "artificial sound speed c: 500 U_max, so that the viscous and membrane pressures (about 1 Pa) "
                 "change the density by less than 1e-3 (Morris 1997's condition; the time step stays viscous)",
                 0.0, false);
  p.declare_choice("equation_of_state", "relative",
                   "p = c^2 rho0 (rho / rho0_i - 1) + p_b (relative) or p = c^2 rho0 rho / rho0_i (absolute): with a "
                   "background pressure the irregular particles next to the membrane start with spurious forces",
                   sph::equation_of_state_names());
  p.declare_real_unbounded("background_pressure", "0", "Pa", "p_b of the relative equation of state");
  p.declare_real("repulsion_strength", "0.01", "",
                 "membrane repulsion D over rho0 c^2 dx^2 (thesis eq. 3.53; 0: off)", 0.0, true);
  p.declare_real("repulsion_range", "0.7", "",
                 "membrane repulsion range r0 over the spacing (the fluid starts at least r0 from the membrane)", 0.0,
                 false, 2.0, true);
  p.declare_real("time_step_factor", "1", "", "time step as a fraction of the stability bound", 0.0, false, 10.0, true);
  declare_viscous_integration_parameters(p);
  p.declare_real("membrane_time_step_factor", "1", "",
                 "the membrane's time-step bound 0.5 sqrt(m/k_eff) times this: at most 1 with explicit viscosity, "
                 "at most 4 with implicit viscosity (its damping keeps the membrane stable; docs/verification/cost-and-performance.md)",
                 0.0, false, 4.0, true);
  p.declare_integer("membrane_check_interval", "20", "steps between the leak and self-crossing checks (0: off)", 0,
                    1000000);
  // Parameter sets.
  for (const SetDefault& d : set_defaults)
    for (const std::string& set : cell_parameter_sets()) {
      const bool strictly_positive = std::string(d.name) == "density_ratio" || std::string(d.name) == "viscosity_ratio" ||
                                     std::string(d.name) == "plasma_density" || std::string(d.name) == "plasma_viscosity" ||
                                     std::string(d.name) == "membrane_modulus";
      p.declare_real(set_name(set, d.name), set == "thesis" ? d.thesis : d.physiological, d.unit,
                     std::string(d.meaning) + " [" + set + " set]", 0.0, !strictly_positive);
    }
  p.declare_choice("thesis.spring_law", "linear", "membrane spring law [thesis set: linear, thesis eq. 2.5]",
                   sph::spring_law_names());
  p.declare_choice("physiological.spring_law", "worm_like_chain",
                   "membrane spring law [physiological set: worm-like chain, Fedosov 2010]",
                   sph::spring_law_names());
  p.declare_flag("thesis.force_per_unit_volume", false,
                 "body force as a pressure gradient, the same force per unit volume for every phase; false: the "
                 "same acceleration (gravity-like, as the thesis) [thesis set]");
  p.declare_flag("physiological.force_per_unit_volume", true,
                 "body force as a pressure gradient, the same force per unit volume for every phase [physiological set]");
  if (!straight) {
    // Driven harder than the parachute (the thesis again gives no value): about 1.5 cm/s (thesis)
    // and 3 mm/s (physiological, Ca about 1) on the throat's centreline without the cell, so that
    // the cell crosses the throat within a few milliseconds, as in thesis fig. 4-18.
    p.set_default("thesis.body_force", "2400");
    p.set_default("physiological.body_force", "600");
    // At that driving the thesis's springs alone stretch in the throat (1.2% at E_s = 4e-3 N/m, 9%
    // at 4e-4): the bilayer is all but inextensible, and a perimeter penalty of 1e-2 N/m holds its
    // length within 1% at every modulus of thesis fig. 4-19 (docs/verification/red-cell.md; 0 gives the springs alone).
    p.set_default("thesis.perimeter_modulus", "1e-2");
    // The throat holds back the flow: the pressure rises by about rho F L / 2 = 60 Pa along the wide
    // end and tapers, which c = 3 m/s keeps within 1% of density (still no shorter a time step
    // than the viscous one at 0.5 um).
    p.set_default("sound_speed", "3");
  }
}

sph::Physics cell_physics(const std::string& set, const ParameterSet& p) {
  sph::Physics physics;
  read_sph_numerics(p, p.real("spacing"), physics);
  physics.interface_viscosity = sph::interface_viscosity_from_string(p.choice("interface_viscosity"));
  physics.reference_density = p.real(set_name(set, "plasma_density"));
  physics.membrane_check_interval = static_cast<int>(p.integer("membrane_check_interval"));
  physics.membrane_time_step_factor = p.real("membrane_time_step_factor");
  if (physics.membrane_time_step_factor > 1.0 && physics.viscous_integration == sph::ViscousIntegration::explicit_step)
    throw InputError("parameter 'membrane_time_step_factor' = '" + p.text("membrane_time_step_factor") +
                     "' needs implicit viscosity (viscous_integration = crank_nicolson or backward_euler); allowed "
                     "with explicit viscosity: <= 1");
  if (physics.shifting_coefficient > 0.0)
    throw InputError("parameter 'shifting_coefficient' = '" + p.text("shifting_coefficient") +
                     "' is not allowed in a scene with a cell (shifting would move fluid across the membrane); "
                     "allowed: 0");
  physics.body_force.x = p.real(set_name(set, "body_force"));
  physics.body_force.per_unit_volume = p.flag(set_name(set, "force_per_unit_volume"));
  return physics;
}

sph::CellPhases cell_phases(const std::string& set, const ParameterSet& p) {
  auto real = [&](const std::string& name) { return p.real(set_name(set, name)); };
  const double rho_p = real("plasma_density"), mu_p = real("plasma_viscosity");
  const double rho_c = rho_p * real("density_ratio"), mu_c = mu_p * real("viscosity_ratio");
  return {{rho_c, mu_c}, {0.5 * (rho_p + rho_c), 0.5 * (mu_p + mu_c)}, p.real("repulsion_range") * p.real("spacing")};
}

sph::MembraneLaws cell_membrane_laws(const std::string& set, const ParameterSet& p, double rest_edge,
                                     const sph::Physics& physics) {
  auto real = [&](const std::string& name) { return p.real(set_name(set, name)); };
  const double spacing = p.real("spacing"), rho_p = real("plasma_density");
  sph::MembraneLaws laws;
  laws.spring = sph::spring_law_from_string(p.choice(set_name(set, "spring_law")));
  laws.spring_constant = real("membrane_modulus") / rest_edge;
  laws.bending_modulus = real("bending_modulus");
  laws.area_modulus = real("area_modulus");
  laws.perimeter_modulus = real("perimeter_modulus");
  laws.repulsion_strength = p.real("repulsion_strength") * rho_p * physics.sound_speed * physics.sound_speed * spacing * spacing;
  laws.repulsion_range = p.real("repulsion_range") * spacing;
  return laws;
}

int cell_membrane_particles(const ParameterSet& p) {
  const coupling::EvansFungShape shape;
  const double spacing = p.real("spacing");
  long n = p.integer("membrane_particles");
  if (n == 0) n = shape.particles_for_spacing(spacing);
  if (n < 16) {
    std::ostringstream m;
    m << "the membrane would have " << n << " particles (perimeter " << shape.perimeter() << " m at spacing "
      << spacing << " m); allowed: at least 16 (a smaller spacing, or membrane_particles >= 16)";
    refuse(p.integer("membrane_particles") == 0 ? "spacing" : "membrane_particles", m.str());
  }
  return static_cast<int>(n);
}

sph::ChannelParticles fill_cell_channel(const coupling::ChannelGeometry& channel, const sph::Physics& physics,
                                        const std::string& set, const ParameterSet& p) {
  const double spacing = p.real("spacing");
  const double support = sph::support_factor(physics.kernel) * physics.smoothing_length;
  if (channel.period < 2.0 * support * (1.0 - 1e-9)) {
    std::ostringstream m;
    m << "the period " << channel.period << " m is shorter than twice the kernel support; allowed: spacing x "
      << "smoothing_ratio such that the support is <= " << 0.5 * channel.period << " m";
    refuse("spacing", m.str());
  }
  const sph::ProfiledChannel walls = channel.profiled_channel();
  {
    std::ostringstream what;
    what << "parameter 'spacing' = " << spacing << " m: the cell's channel";
    require_memory_for(sph::profiled_channel_lattice_points(walls, spacing, sph::wall_rows_for_support(support, spacing)),
                       cell_bytes_per_particle, what.str());
  }
  return sph::fill_profiled_channel(walls, spacing, sph::wall_rows_for_support(support, spacing),
                                    {p.real(set_name(set, "plasma_density")), p.real(set_name(set, "plasma_viscosity"))});
}

DimensionlessGroups cell_groups(const std::string& set, const ParameterSet& p, const sph::Membrane& membrane,
                                double velocity, double width) {
  auto real = [&](const std::string& name) { return p.real(set_name(set, name)); };
  const double rho_p = real("plasma_density"), mu_p = real("plasma_viscosity");
  const double rho_c = rho_p * real("density_ratio"), mu_c = mu_p * real("viscosity_ratio");
  const double modulus = real("membrane_modulus");
  DimensionlessGroups g;
  const double r0 = membrane.rest_perimeter / (2.0 * M_PI);
  g.capillary_number = mu_p * velocity / modulus;
  g.confinement = 2.0 * r0 / width;
  g.viscosity_ratio = mu_c / mu_p;
  g.density_ratio = rho_c / rho_p;
  g.reduced_area = 4.0 * M_PI * membrane.rest_area / (membrane.rest_perimeter * membrane.rest_perimeter);
  g.reynolds_number = rho_p * velocity * width / mu_p;
  g.bending_number = membrane.laws.bending_modulus / (modulus * r0 * r0);
  g.perimeter_number = membrane.laws.perimeter_modulus / modulus;
  return g;
}

CellScene make_cell_scene(CellSceneKind kind, const std::string& set, const ParameterSet& p) {
  if (kind == CellSceneKind::suspension)
    throw std::invalid_argument("make_cell_scene: a suspension is made by make_suspension_scene");
  auto real = [&](const std::string& name) { return p.real(set_name(set, name)); };
  CellScene scene;
  scene.kind = kind;
  scene.set = set;
  const double spacing = p.real("spacing");

  // The channel: the one description (coupling::ChannelGeometry), filled on a lattice.
  try {
    if (kind == CellSceneKind::parachute) {
      scene.channel = coupling::ChannelGeometry::straight(p.real("channel_width"), p.real("channel_length"));
    } else {
      scene.channel = contraction_geometry(p);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("channel geometry: ") + e.what());
  }
  const coupling::ChannelGeometry& channel = scene.channel;
  const double cell_x = p.real("cell_x");
  if (cell_x >= channel.period) {
    std::ostringstream m;
    m << "= " << cell_x << " m places the cell outside the period; allowed: 0 <= cell_x < " << channel.period << " m";
    refuse("cell_x", m.str());
  }
  const double narrowest = channel.narrowest_width();
  require_spacing_fits(channel, spacing, "spacing");

  // Phases.
  scene.plasma_density = real("plasma_density");
  scene.plasma_viscosity = real("plasma_viscosity");
  scene.physics = cell_physics(set, p);
  sph::Physics& physics = scene.physics;
  scene.fill = fill_cell_channel(channel, physics, set, p);

  // The cell: the Evans-Fung section at equal arc length, long axis across the flow.
  const coupling::EvansFungShape shape;
  const int n = cell_membrane_particles(p);
  const double cell_y = channel.centre_y + p.real("cell_y_offset");
  const sph::Contour contour = shape.contour(n, cell_x, cell_y, p.real("cell_angle") * M_PI / 180.0);
  try {
    sph::add_cell(scene.fill, channel.profiled_channel(), contour, cell_phases(set, p));
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("parameters 'cell_x', 'cell_y_offset', 'cell_angle' and the channel's widths: the "
                                 "cell does not fit the channel: ") + e.what());
  }
  sph::set_masses_from_number_density(scene.fill.particles, scene.fill.domain, physics.kernel,
                                      physics.smoothing_length);
  contour.centroid(scene.initial_centroid_x, scene.initial_centroid_y);

  // The membrane laws, in physical units (membrane.h).
  scene.membrane_modulus = real("membrane_modulus");
  const sph::MembraneLaws laws = cell_membrane_laws(set, p, contour.perimeter() / double(n), physics);
  scene.spring_constant = laws.spring_constant;
  scene.membrane = sph::make_membrane(contour, laws);

  // Dimensionless groups (docs/physics.md section 3), with the centreline velocity at the narrowest
  // section by lubrication theory, U = 1.5 Q / W_min (exact for the straight channel, F W^2/(8 nu)).
  scene.channel_velocity =
      1.5 * channel.lubrication_flow_rate(physics.body_force.x, scene.plasma_viscosity / scene.plasma_density) / narrowest;
  physics.speed_limit = 20.0 * scene.channel_velocity;
  scene.groups = cell_groups(set, p, scene.membrane, scene.channel_velocity, narrowest);
  return scene;
}

CellDiagnostics shape_diagnostics(const sph::Contour& c, double rest_area, double rest_perimeter) {
  CellDiagnostics d;
  d.area = c.area();
  d.perimeter = c.perimeter();
  d.area_drift = d.area / rest_area - 1.0;
  d.perimeter_drift = d.perimeter / rest_perimeter - 1.0;
  double cx, cy;
  c.centroid(cx, cy);
  d.centroid_x = cx;
  d.centroid_y = cy;
  d.length_x = c.extent_x();
  d.length_y = c.extent_y();
  d.di_extents = d.length_x / d.length_y;
  d.di_axes = c.principal_axes_ratio();

  // Where the line y = cy crosses the contour: the rear and front faces on the centreline.
  double rear = std::numeric_limits<double>::infinity(), front = -rear;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::size_t l = (k + 1) % c.size();
    if ((c.y[k] - cy) * (c.y[l] - cy) > 0.0 || c.y[k] == c.y[l]) continue;
    const double x = c.x[k] + (cy - c.y[k]) / (c.y[l] - c.y[k]) * (c.x[l] - c.x[k]);
    rear = std::min(rear, x);
    front = std::max(front, x);
  }
  const double x_min = *std::min_element(c.x.begin(), c.x.end()), x_max = *std::max_element(c.x.begin(), c.x.end());
  d.rear_x = x_min;
  d.front_x = x_max;
  d.rear_dimple = rear - x_min;
  d.front_dimple = x_max - front;
  return d;
}

FlowMeans flow_means(const sph::Particles& p, std::size_t cells) {
  std::vector<double> mass(cells, 0.0), mx(cells, 0.0), my(cells, 0.0);
  double volume = 0.0, flux = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sph::Kind::wall) continue;
    const double v = p.m[i] / p.rho[i];
    volume += v;
    flux += v * p.vx[i];
    if (p.cell[i] >= 0) {
      const std::size_t c = static_cast<std::size_t>(p.cell[i]);
      mass[c] += p.m[i];
      mx[c] += p.m[i] * p.vx[i];
      my[c] += p.m[i] * p.vy[i];
    }
  }
  FlowMeans means;
  means.u_mean = flux / volume;
  for (std::size_t c = 0; c < cells; ++c) {
    means.u_cell.push_back(mx[c] / mass[c]);
    means.v_cell.push_back(my[c] / mass[c]);
  }
  return means;
}

CellDiagnostics diagnose_cell(const sph::Simulation& simulation, const CellScene& scene, double previous_centroid_x) {
  const sph::Contour c = simulation.membrane_contour();
  CellDiagnostics d = shape_diagnostics(c, scene.membrane.rest_area, scene.membrane.rest_perimeter);
  d.time = simulation.time();
  const sph::Domain& domain = simulation.domain();
  const double reference = std::isnan(previous_centroid_x) ? scene.initial_centroid_x : previous_centroid_x;
  const double continued = reference + domain.minimum_image_dx(d.centroid_x - reference);
  d.rear_x += continued - d.centroid_x;
  d.front_x += continued - d.centroid_x;
  d.centroid_x = continued;
  const sph::MembraneDeformation deformation =
      sph::membrane_deformation(simulation.particles(), simulation.membrane_ring(), simulation.membrane(), domain);
  d.max_strain = deformation.max_strain;
  d.bending_measure = deformation.bending_measure;

  const sph::Particles& p = simulation.particles();
  const FlowMeans means = flow_means(p, 1);
  d.u_cell = means.u_cell[0];
  d.v_cell = means.v_cell[0];
  d.u_mean = means.u_mean;
  d.leaked = sph::leaked_particles(p, c, domain).count;
  d.self_crossing = c.self_intersects() ? 1.0 : 0.0;
  return d;
}

bool is_parachute(const CellDiagnostics& d) {
  return d.rear_dimple > parachute_rear_dimple * d.length_x && d.front_dimple < parachute_front_dimple * d.length_x;
}

}  // namespace studies
