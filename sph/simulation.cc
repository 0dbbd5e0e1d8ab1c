#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph {

namespace {

void require_positive(const char* name, double value) {
  if (!(value > 0.0)) {
    std::ostringstream message;
    message << name << " = " << value << " is not allowed; it must be > 0";
    throw std::invalid_argument(message.str());
  }
}

double checked_support_radius(const Physics& physics) {
  require_positive("smoothing_length", physics.smoothing_length);
  return support_factor(physics.kernel) * physics.smoothing_length;
}

// The particle spacing, from the particles' own volumes: sqrt of the mean m / rho0 over the
// particles that are not walls (the smoothing length if there are none, or their volumes are not).
double particle_spacing(const Particles& p, const Physics& physics) {
  double volume = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!is_wall(p.kind[i]) && p.m[i] > 0.0 && p.rho0[i] > 0.0) {
      volume += p.m[i] / p.rho0[i];
      ++count;
    }
  const double spacing = count > 0 ? std::sqrt(volume / double(count)) : 0.0;
  return std::isfinite(spacing) && spacing > 0.0 ? spacing : physics.smoothing_length;
}

}  // namespace

Simulation::Simulation(Particles particles, const Physics& physics, const Domain& domain, Membrane membrane)
    : Simulation(std::move(particles), physics, domain,
                 membrane.empty() ? std::vector<Membrane>{} : std::vector<Membrane>{std::move(membrane)}) {}

Simulation::Simulation(Particles particles, const Physics& physics, const Domain& domain, std::vector<Membrane> membranes)
    : particles_(std::move(particles)),
      physics_(physics),
      domain_(domain),
      neighbours_(domain, checked_support_radius(physics), physics.neighbour_skin * checked_support_radius(physics)),
      row_order_(domain, particle_spacing(particles_, physics)),
      membranes_(std::move(membranes)),
      partitions_(physics.measured_thread_split) {
  require_positive("sound_speed", physics.sound_speed);
  require_positive("reference_density", physics.reference_density);
  if (physics.xsph_epsilon < 0.0 || physics.xsph_epsilon > 1.0) {
    std::ostringstream message;
    message << "xsph_epsilon = " << physics.xsph_epsilon << " is not allowed; allowed: 0 <= eps <= 1";
    throw std::invalid_argument(message.str());
  }
  require_positive("time_step_factor", physics.time_step_factor);
  const double membrane_factor_limit = physics.viscous_integration == ViscousIntegration::explicit_step ? 1.0 : 4.0;
  if (!(physics.membrane_time_step_factor > 0.0 && physics.membrane_time_step_factor <= membrane_factor_limit)) {
    std::ostringstream message;
    message << "membrane_time_step_factor = " << physics.membrane_time_step_factor << " is not allowed with "
            << to_string(physics.viscous_integration) << " viscosity; allowed: 0 < factor <= " << membrane_factor_limit;
    throw std::invalid_argument(message.str());
  }
  if (physics_.speed_limit <= 0.0) physics_.speed_limit = 0.5 * physics.sound_speed;
  dual_ = physics.time_stepping == TimeStepping::dual;
  if (dual_ && physics.viscous_integration != ViscousIntegration::explicit_step)
    throw std::invalid_argument("time_stepping = dual needs viscous_integration = explicit (with " +
                                to_string(physics.viscous_integration) +
                                " the viscous term no longer bounds the step); allowed: single");
  if (physics.kernel_correction && physics.viscosity != ViscosityForm::morris)
    throw std::invalid_argument("kernel_correction needs viscosity_form = morris (it corrects the Morris "
                                "viscous term); allowed with strain_rate: off");
  if (!(physics.shifting_coefficient >= 0.0 && physics.shifting_coefficient <= 2.0)) {
    std::ostringstream message;
    message << "shifting_coefficient = " << physics.shifting_coefficient
            << " is not allowed; allowed: 0 <= coefficient <= 2 (0: off)";
    throw std::invalid_argument(message.str());
  }
  if (physics.shifting_coefficient > 0.0 && has_cell())
    throw std::invalid_argument("particle shifting is not allowed in a scene with a cell (it would move fluid "
                                "across the membrane); allowed: shifting_coefficient = 0");
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (is_wall(particles_.kind[i])) continue;
    max_kinematic_viscosity_ = std::max(max_kinematic_viscosity_, particles_.mu[i] / particles_.rho[i]);
    particles_.x[i] = domain_.wrap_x(particles_.x[i]);
    particles_.y[i] = domain_.wrap_y(particles_.y[i]);
  }
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    particles_.ghost_vx[i] = particles_.vx[i];
    particles_.ghost_vy[i] = particles_.vy[i];
  }
  // The fastest phase's sound speed bounds the step: c_i^2 = c^2 rho0 / rho0_i (equation_of_state).
  double lightest = physics.reference_density;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!is_wall(particles_.kind[i])) lightest = std::min(lightest, particles_.rho0[i]);
  max_sound_speed_ = physics.sound_speed * std::sqrt(physics.reference_density / lightest);
  multiphase_ = has_cell();
  {
    std::size_t first = particles_.size();
    for (std::size_t i = 0; i < particles_.size() && !multiphase_; ++i) {
      if (is_wall(particles_.kind[i])) continue;
      if (first == particles_.size()) first = i;
      multiphase_ = particles_.rho0[i] != particles_.rho0[first] || particles_.mu[i] != particles_.mu[first];
    }
  }
  if (has_cell()) {
    std::size_t ring_total = 0;
    for (const Membrane& m : membranes_) {
      ring_total += m.size();
      ring_sizes_.push_back(static_cast<std::int32_t>(m.size()));
      // The repulsion acts in the pair loop between any two membranes: one law for all.
      if (m.laws.repulsion_strength != membranes_[0].laws.repulsion_strength ||
          m.laws.repulsion_range != membranes_[0].laws.repulsion_range)
        throw std::invalid_argument("the cells' membranes have different repulsions; allowed: one strength and range");
    }
    if (particles_.count(Kind::membrane) != ring_total) {
      std::ostringstream message;
      message << "the particles include " << particles_.count(Kind::membrane) << " membrane particles but the "
              << membranes_.size() << " membranes have " << ring_total << " ring positions";
      throw std::invalid_argument(message.str());
    }
    find_rings();
    membrane_mass_ = particles_.m[rings_[0][0]];
    for (const auto& ring : rings_)
      for (std::uint32_t i : ring) membrane_mass_ = std::min(membrane_mass_, particles_.m[i]);
  } else if (particles_.count(Kind::membrane) > 0) {
    throw std::invalid_argument("the particles include membrane particles but no membrane was given");
  }
  if (physics.viscous_integration != ViscousIntegration::explicit_step) {
    if (physics.viscosity != ViscosityForm::morris)
      throw std::invalid_argument("viscous_integration = " + to_string(physics.viscous_integration) +
                                  " needs viscosity_form = morris; allowed with strain_rate: explicit");
    const double theta = physics.viscous_integration == ViscousIntegration::crank_nicolson ? 0.5 : 1.0;
    implicit_viscosity_ = std::make_unique<ImplicitViscosity>(
        theta, physics.implicit_viscosity_tolerance, physics.implicit_viscosity_max_iterations,
        physics.measured_thread_split);
  }
  choose_step_functions();
  update_neighbours(true);
  // The first advection step, before the first evaluation: shifting by speed scales with it.
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!is_wall(particles_.kind[i]))
      max_speed_ = std::max(max_speed_, std::hypot(particles_.vx[i], particles_.vy[i]));
  advection_elapsed_ = 0.0;
  advection_interval_ = advection_interval_now();
  ends_advection_step_ = true;  // the first evaluation is a whole one
  (this->*rates_function_)(0.0);
  if (physics.forced_time_step > 0.0) {
    const double bound = time_step_bounds_now().smallest();
    if (physics.forced_time_step > bound) {
      std::ostringstream message;
      message << "time_step = " << physics.forced_time_step
              << " s is above the stability bound; allowed: <= " << bound
              << " s (Morris 1997: 0.25 h/c, 0.125 h^2/nu, 0.25 sqrt(h/|a|))";
      throw std::invalid_argument(message.str());
    }
  }
}

SimulationState Simulation::state() const {
  SimulationState s;
  s.particles = particles_;
  s.time = time_;
  s.time_error = time_error_;
  s.rates_time = rates_time_;
  s.max_acceleration = max_acceleration_;
  s.membrane_stiffness = membrane_stiffness_;
  s.advection_interval = advection_interval_;
  s.advection_elapsed = advection_elapsed_;
  s.advection_steps = advection_steps_;
  s.steps = steps_;
  s.pair_interactions = pair_interactions_;
  s.neighbour_builds = neighbours_.builds();
  s.built_x = neighbours_.built_x();
  s.built_y = neighbours_.built_y();
  if (implicit_viscosity_) {
    s.viscous_operator = viscous_operator_;
    s.implicit_viscosity = implicit_viscosity_->state(neighbours_);
  }
  return s;
}

void Simulation::restore(const SimulationState& s) {
  const std::size_t n = particles_.size();
  const Particles& q = s.particles;
  auto refuse = [](const std::string& why) {
    throw std::invalid_argument("the saved state is not of this scene: " + why);
  };
  if (q.size() != n) refuse(std::to_string(q.size()) + " particles, the scene has " + std::to_string(n));
  for (const auto* a : {&q.y, &q.vx, &q.vy, &q.ax, &q.ay, &q.rho, &q.drho, &q.p, &q.m, &q.mu, &q.rho0, &q.xsph_vx,
                        &q.xsph_vy, &q.wall_nx, &q.wall_ny, &q.wall_depth, &q.ghost_vx, &q.ghost_vy, &q.strain_xx,
                        &q.strain_xy, &q.strain_yy, &q.prior_ax, &q.prior_ay, &q.shift_x, &q.shift_y, &q.shift_vx, &q.shift_vy,
                        &q.correction_xx, &q.correction_xy, &q.correction_yy})
    if (a->size() != n) refuse("its particle arrays have different lengths");
  if (q.kind.size() != n || q.id.size() != n || q.ring.size() != n || q.cell.size() != n || s.built_x.size() != n || s.built_y.size() != n)
    refuse("its particle arrays have different lengths");
  // The same particles: every id once, of the kind it has in the scene.
  std::vector<Kind> kind_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (particles_.id[i] < 0 || std::size_t(particles_.id[i]) >= n) refuse("the scene's ids are not 0 .. n-1");
    kind_of[std::size_t(particles_.id[i])] = particles_.kind[i];
  }
  std::vector<char> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t id = q.id[i];
    if (id < 0 || std::size_t(id) >= n || seen[std::size_t(id)] || kind_of[std::size_t(id)] != q.kind[i])
      refuse("particle id " + std::to_string(id) + " is not one of the scene's, or not of its kind");
    seen[std::size_t(id)] = 1;
  }
  particles_ = q;
  time_ = s.time;
  time_error_ = s.time_error;
  rates_time_ = s.rates_time;
  max_acceleration_ = s.max_acceleration;
  membrane_stiffness_ = s.membrane_stiffness;
  advection_interval_ = s.advection_interval;
  advection_elapsed_ = s.advection_elapsed;
  advection_steps_ = s.advection_steps;
  steps_ = s.steps;
  pair_interactions_ = s.pair_interactions;
  neighbours_.restore(s.built_x, s.built_y, s.neighbour_builds);
  if (has_cell()) find_rings();
  if (implicit_viscosity_) {
    if (s.viscous_operator.weight.size() != neighbours_.entries() || s.viscous_operator.wall_diagonal.size() != n)
      refuse("its viscous operator does not fit the neighbour lists");
    viscous_operator_ = s.viscous_operator;
    implicit_viscosity_->restore(particles_, neighbours_, s.implicit_viscosity);
  }
}

}  // namespace sph
