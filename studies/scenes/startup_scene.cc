#include "studies/scenes/startup_scene.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "studies/harness/input_error.h"
#include "studies/harness/memory.h"
#include "studies/scenes/sph_numerics.h"
#include "sph/kernels.h"

namespace studies {

namespace {

// The lattice number Lambda = U_ref l^2 / (nu dx) = Re l / dx up to which equation_of_state = auto is
// absolute: the ratio of the pressure barrier between sliding rows, c^2 rho0 over dx at Mach 0.1,
// to the viscous stress that shears them (docs/verification/startup-flows.md, over Reynolds numbers).
constexpr double creeping_lattice_number = 4.0;

// The parameters with equation_of_state = auto made what it stands for at this lattice number: up
// to the limit p = c^2 rho, unshifted unless shifting is set; above it p = c^2 (rho - rho0) + p_b,
// shifted by speed at C = 1 unless shifting is set.
ParameterSet resolve_equation_of_state(ParameterSet p, double lattice_number) {
  if (p.choice("equation_of_state") != "auto") return p;
  const bool creeping = lattice_number <= creeping_lattice_number;
  p.set("equation_of_state", creeping ? "absolute" : "relative");
  if (!creeping && p.real("shifting_coefficient") == 0.0) {
    p.set("shifting_coefficient", "1");
    p.set("shifting_scale", "speed");
  }
  return p;
}

}  // namespace

std::string to_string(StartupFlowKind kind) {
  return kind == StartupFlowKind::couette ? "couette" : "poiseuille";
}

void declare_startup_scene_parameters(ParameterSet& p, StartupFlowKind kind) {
  p.declare_real("channel_width", "1e-3", "m", "gap l between the plates", 0.0, false);
  const bool couette = kind == StartupFlowKind::couette;
  // Couette's period holds two quintic supports at h = 1.5 dx and 10 across (below).
  p.declare_real("channel_length", couette ? "0.9e-3" : "0.6e-3", "m",
                 "periodic length along x (the thesis' 0.5e-3 is too short for the quintic support at 10 "
                 "particles across: the period must be >= 2 x 3h)",
                 0.0, false);
  p.declare_real("kinematic_viscosity", "1e-6", "m^2/s", "kinematic viscosity nu of the fluid", 0.0, false);
  p.declare_real("density", "1e3", "kg/m^3", "reference density rho0 of the fluid", 0.0, false);
  if (!couette)
    p.declare_real("body_force", "2e-4", "m/s^2", "body force F along x driving the flow from t = 0",
                   0.0, false);
  else
    p.declare_real("wall_velocity", "2.5e-5", "m/s", "velocity v0 of the upper plate from t = 0", 0.0,
                   false);
  // Morris 1997's walls (docs/verification/startup-flows.md, why two defaults differ from Morris
  // 1997), and a sound speed that follows the flow: Mach 0.1 of the exact solution's U_ref.
  declare_sph_numerics_parameters(p, "0",
                                  "0: ten times the exact solution's largest speed U_ref (Mach 0.1); else Mach number "
                                  "U_ref / c <= 0.1 (docs/physics.md section 1)",
                                  true);
  p.set_default("wall_model", "morris");
  p.add_choice("equation_of_state", "auto",
               "auto: by the lattice number Re l / dx, absolute up to " + number(creeping_lattice_number) +
                   ", above it relative with particle shifting (by speed at C = 1 unless shifting_coefficient is "
                   "set above 0; docs/verification/startup-flows.md, over Reynolds numbers)");
  if (couette) {
    // Sliding plates: the summation density of the wall layer changes as the wall lattice slides
    // past the fluid's (a first-order error), and at h = dx the lattice error of the viscous sum is
    // a resolution-independent 0.6% of the decay rate (docs/verification/startup-flows.md, Couette).
    p.set_default("density_form", "continuity");
    p.set_default("smoothing_ratio", "1.5");
  } else {
    // The background pressure of p = c^2 rho keeps the lattice of a slow flow even and locks the
    // lattice of a fast one, which shifting keeps even (docs/verification/startup-flows.md, over
    // Reynolds numbers).
    p.set_default("equation_of_state", "auto");
  }
  p.declare_real("viscous_regularisation", "1e-4", "",
                 "eta^2 / h^2 in the Morris viscous term's r^2 + eta^2 (Morris 1997: 0.01, which biases the "
                 "viscous term by about 0.7% at any resolution; docs/verification/startup-flows.md)",
                 0.0, false);
  p.declare_real("morris_beta_max", "10", "",
                 "bound on the Morris wall extrapolation factor beta = 1 + d_B/d_A (Morris 1997: 1.5, which "
                 "makes the wall slip by O(dx); docs/verification/startup-flows.md)",
                 1.0, true);
  p.declare_real("xsph_epsilon", "0", "", "XSPH factor eps (0: off)", 0.0, true, 1.0, true);
  p.declare_real("time_step", "0", "s", "forced time step (0: from the stability bounds)", 0.0, true);
  p.declare_choice("particle_mass", "rho0_dx2",
                   "rho0_dx2: m = rho0 dx^2, the lattice starts at rho0 sum_j W_ij dx^2 (1.0105 rho0 for Wendland "
                   "C2 at h = 1.3 dx, 1.00006 rho0 for the quintic at h = dx); number_density: m = rho0 / sum_j W_ij "
                   "of the lattice (Hu & Adams 2006), every particle starts at rho0",
                   {"rho0_dx2", "number_density"});
}

StartupScene make_startup_scene(StartupFlowKind kind, int particles_across, const ParameterSet& p) {
  StartupScene scene{kind, coupling::ChannelGeometry::straight(p.real("channel_width"), p.real("channel_length")),
                     {}, {}, nullptr};
  const double gap = p.real("channel_width");
  const double nu = p.real("kinematic_viscosity"), rho0 = p.real("density");
  const bool couette = kind == StartupFlowKind::couette;
  const double wall_velocity = couette ? p.real("wall_velocity") : 0.0;

  const reference_fem::PlateFlowParameters plates{gap, nu};
  if (couette) scene.exact = std::make_unique<reference_fem::CouetteSeries>(plates, wall_velocity);
  else scene.exact = std::make_unique<reference_fem::PoiseuilleSeries>(plates, p.real("body_force"));

  sph::Physics& physics = scene.physics;
  const double spacing = gap / particles_across;
  scene.lattice_number = scene.exact->reference_velocity() * gap * gap / (nu * spacing);
  read_sph_numerics(resolve_equation_of_state(p, scene.lattice_number), spacing, physics);
  physics.reference_density = rho0;
  physics.viscous_regularisation = p.real("viscous_regularisation");
  physics.morris_beta_max = p.real("morris_beta_max");
  physics.xsph_epsilon = p.real("xsph_epsilon");
  physics.forced_time_step = p.real("time_step");
  if (!couette) physics.body_force.x = p.real("body_force");
  if (physics.sound_speed == 0.0) physics.sound_speed = 10.0 * scene.exact->reference_velocity();
  // The expected maximum speed is U_ref; ten times that means the run has gone wrong.
  physics.speed_limit = 10.0 * scene.exact->reference_velocity();

  const double support = sph::support_factor(physics.kernel) * physics.smoothing_length;
  if (p.real("channel_length") < 2.0 * support * (1.0 - 1e-9)) {
    std::ostringstream message;
    message << "parameter 'channel_length' = " << p.real("channel_length") << " m: shorter than twice the kernel "
            << "support at " << particles_across << " particles across; allowed: >= " << 2.0 * support << " m";
    throw InputError(message.str());
  }
  const sph::StraightChannel plates_channel = scene.channel.straight_channel(0.0, wall_velocity);
  const int wall_rows = sph::wall_rows_for_support(support, spacing);
  require_memory_for(sph::straight_channel_particles(plates_channel, particles_across, wall_rows),
                     fluid_bytes_per_particle, "the start-up scene at " + std::to_string(particles_across) + " particles across (its resolution)");
  scene.fill = sph::fill_straight_channel(plates_channel, particles_across, wall_rows, {rho0, nu * rho0});
  if (p.choice("particle_mass") == "number_density") {
    // The lattice's number density sigma = sum_j W_ij (the particle itself included), the same for
    // every particle of the fill's lattice, walls included; m = rho0 / sigma.
    const double dx = scene.fill.spacing_x, dy = scene.fill.spacing_y;
    const double sigma = sph::with_kernel(physics.kernel, physics.smoothing_length, [&](const auto& kernel) {
      const int reach = static_cast<int>(std::ceil(kernel.radius() / std::min(dx, dy)));
      double sum = 0.0;
      for (int k = -reach; k <= reach; ++k)
        for (int l = -reach; l <= reach; ++l) sum += kernel.value(std::hypot(k * dx, l * dy));
      return sum;
    });
    for (double& m : scene.fill.particles.m) m = rho0 / sigma;
  }
  return scene;
}

StartupScene make_square_startup_scene(StartupFlowKind kind, std::size_t particles, ParameterSet p) {
  std::ostringstream width;
  width.precision(17);
  width << p.real("channel_width");
  p.set("channel_length", width.str());
  const int across = std::max(8, static_cast<int>(std::lround(std::sqrt(double(particles)))));
  return make_startup_scene(kind, across, p);
}

ComparisonAtTime compare_with_series(const sph::Simulation& simulation, const StartupScene& scene) {
  ComparisonAtTime c;
  c.time = simulation.time();
  const sph::Particles& p = simulation.particles();
  const double lower = scene.channel.lower_wall(0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::fluid) continue;
    c.y.push_back(p.y[i] - lower);
    c.u_sph.push_back(p.vx[i]);
  }
  c.u_exact = scene.exact->velocity(c.y, c.time);
  c.errors = coupling::relative_errors(c.u_sph, c.u_exact, scene.exact->reference_velocity());
  return c;
}

void write_comparisons(Hdf5File& h5, const std::string& group, const std::vector<ComparisonAtTime>& comparisons,
                       const std::string& reference) {
  std::vector<double> times, l2, linf;
  for (std::size_t k = 0; k < comparisons.size(); ++k) {
    const ComparisonAtTime& c = comparisons[k];
    const std::string g = group + "/t" + std::to_string(k);
    h5.attribute(g, "time_s", c.time);
    h5.write(g, "y", c.y);
    h5.write(g, "u_sph", c.u_sph);
    h5.write(g, reference, c.u_exact);
    times.push_back(c.time);
    l2.push_back(c.errors.l2);
    linf.push_back(c.errors.linf);
  }
  h5.write(group, "times", times);
  h5.write(group, "L2", l2);
  h5.write(group, "Linf", linf);
}

void add_to_record(RunRecord& record, const std::vector<ComparisonAtTime>& comparisons) {
  record.numbers["comparisons"] = double(comparisons.size());
  for (std::size_t k = 0; k < comparisons.size(); ++k) {
    const std::string t = "t" + std::to_string(k) + "_";
    record.numbers[t + "time"] = comparisons[k].time;
    record.arrays[t + "y"] = comparisons[k].y;
    record.arrays[t + "u_sph"] = comparisons[k].u_sph;
  }
}

std::vector<ComparisonAtTime> comparisons_from_record(const RunRecord& record, const StartupScene& scene) {
  std::vector<ComparisonAtTime> comparisons(static_cast<std::size_t>(record.number("comparisons")));
  for (std::size_t k = 0; k < comparisons.size(); ++k) {
    const std::string t = "t" + std::to_string(k) + "_";
    ComparisonAtTime& c = comparisons[k];
    c.time = record.number(t + "time");
    c.y = record.array(t + "y");
    c.u_sph = record.array(t + "u_sph");
    c.u_exact = scene.exact->velocity(c.y, c.time);
    c.errors = coupling::relative_errors(c.u_sph, c.u_exact, scene.exact->reference_velocity());
  }
  return comparisons;
}

}  // namespace studies

namespace studies {

namespace {
constexpr double developed_time = 0.225;  // in viscous times l^2/nu: past the impulsive start

// The start-up acceptance at 40 across, at n across by the first-order factor 40/n.
std::string at_resolution(double at_40, int n) { return number(at_40 * 40.0 / double(n)); }
}  // namespace

const CheckDefinition sundials_against_series_check{
    "sundials_against_series", "max |u_SUNDIALS - u_series| / U_ref over the plates", "", BoundKind::at_most, "1e-8",
    "1e-8", "the series solution (Morris, Fox & Zhu 1997, sections 4.1-4.2)",
    "a reference must be three orders more accurate than the SPH errors it judges (1e-5 U_ref and up); 1e-8 is also "
    "1000 times CVODE's relative tolerance (1e-11), what a BDF integration's global error may grow to"};

StartupChecks startup_checks(const std::string& reference, int full_finest, int quick_finest) {
  const std::string ladder = " at the ladder's finest, " + std::to_string(full_finest) + " across (quick: " +
                             std::to_string(quick_finest) + "), by the first-order factor 40/n";
  return {
      {"L2", "L2 error / U_ref at the finest resolution, every comparison time", "", BoundKind::at_most,
       at_resolution(1e-2, full_finest), at_resolution(1e-2, quick_finest), reference,
       "the start-up acceptance, 1% of U_ref at 40 particles across (PySPH's transport-velocity Poiseuille example "
       "publishes 0.69% at 60)," + ladder},
      {"L2_developed", "L2 error / U_ref at the finest resolution, comparison times t >= 0.225 l^2/nu", "",
       BoundKind::at_most, at_resolution(3e-3, full_finest), at_resolution(3e-3, quick_finest), reference,
       "past the impulsive start the profile is smooth and the error is the scheme's: 0.3% of U_ref at 40 across," +
           ladder},
      {"Linf", "Linf error / U_ref at the finest resolution, every comparison time", "", BoundKind::at_most,
       at_resolution(2.5e-2, full_finest), at_resolution(2.5e-2, quick_finest), reference,
       "2.5 times the L2 acceptance (the start's error sits in the rows next to the walls, where the largest is 2-3 "
       "times the root mean square; a local defect, a slipping wall, exceeds it)," + ladder},
      {"L2_order", "observed order of the L2 error between successive resolutions, every comparison time", "",
       BoundKind::at_least, "1.5", "1.5", reference,
       "the scheme is second order in dx at fixed h/dx; 0.5 below 2 leaves room for the pre-asymptotic range, and a "
       "first-order error (a slipping wall, a smoothing length too short for the kernel) falls below it"}};
}

void declare_startup_checks(ParameterSet& p, const StartupChecks& checks, bool quick) {
  for (const CheckDefinition* d : {&checks.l2, &checks.l2_developed, &checks.linf, &checks.order})
    declare_check(p, *d, quick);
}

void check_startup_ladder(Verdict& verdict, const StartupChecks& checks, const std::string& label,
                          const std::vector<StartupRung>& ladder, double viscous_time, bool with_order) {
  const std::string prefix = label.empty() ? "" : label + ", ";
  auto where = [&](const std::string& n, double t) { return prefix + "n = " + n + ", t = " + number(t) + " s"; };
  const StartupRung& finest = ladder.back();
  for (const ComparisonAtTime& c : *finest.comparisons) {
    const std::string n = std::to_string(finest.resolution);
    verdict.add(checks.l2, where(n, c.time), c.errors.l2);
    if (c.time >= developed_time * viscous_time * (1.0 - 1e-12)) verdict.add(checks.l2_developed, where(n, c.time), c.errors.l2);
    verdict.add(checks.linf, where(n, c.time), c.errors.linf);
  }
  if (!with_order) return;
  for (std::size_t k = 1; k < ladder.size(); ++k)
    for (std::size_t t = 0; t < ladder[k].comparisons->size(); ++t) {
      const ComparisonAtTime& c = (*ladder[k].comparisons)[t];
      verdict.add(checks.order,
                  where(std::to_string(ladder[k - 1].resolution) + " -> " + std::to_string(ladder[k].resolution), c.time),
                  coupling::observed_order((*ladder[k - 1].comparisons)[t].errors.l2, c.errors.l2,
                                           ladder[k - 1].resolution, ladder[k].resolution));
    }
}

}  // namespace studies
