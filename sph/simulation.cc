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

// Morris 1997 (section 3.2): the factor beta = min(beta_max, 1 + d_B / d_A) by which the velocity
// difference to wall particle B is extrapolated, d_B the depth of B behind the wall line, d_A the
// distance of fluid particle A in front of it along B's normal; (dx, dy) = x_A - x_B.
inline double morris_wall_factor(const Particles& p, std::size_t b, double dx, double dy, double beta_max) {
  const double d_b = p.wall_depth[b];
  const double d_a = dx * p.wall_nx[b] + dy * p.wall_ny[b] - d_b;
  return d_a > 0.0 ? std::min(beta_max, 1.0 + d_b / d_a) : beta_max;
}

// The velocity difference v_ij = v_i - v_j a pair sees in the viscous term, with the wall model's
// velocity for a wall particle (docs/physics.md section 1, "Walls").
template <WallModel wall>
inline void viscous_velocity_difference(const Particles& p, std::size_t i, std::size_t j, double dx,
                                        double dy, double beta_max, double& vx, double& vy) {
  const bool wall_i = is_wall(p.kind[i]), wall_j = is_wall(p.kind[j]);
  if (wall == WallModel::dummy || wall_i == wall_j) {
    vx = p.vx[i] - p.vx[j];
    vy = p.vy[i] - p.vy[j];
    return;
  }
  if constexpr (wall == WallModel::morris) {
    // v_A - v_B = beta (v_A - v_w), A the fluid particle, B the wall particle.
    const std::size_t a = wall_i ? j : i, b = wall_i ? i : j;
    const double sign = wall_i ? -1.0 : 1.0;  // (dx, dy) = x_i - x_j; x_A - x_B = sign (dx, dy)
    const double beta = morris_wall_factor(p, b, sign * dx, sign * dy, beta_max);
    vx = sign * beta * (p.vx[a] - p.vx[b]);
    vy = sign * beta * (p.vy[a] - p.vy[b]);
  } else {
    // Adami, Hu & Adams 2012 (section 2.3): the wall particle carries 2 v_wall - v~ (ghost_v).
    if (wall_j) {
      vx = p.vx[i] - p.ghost_vx[j];
      vy = p.vy[i] - p.ghost_vy[j];
    } else {
      vx = p.ghost_vx[i] - p.vx[j];
      vy = p.ghost_vy[i] - p.vy[j];
    }
  }
}

// The Morris viscous pair coefficient c_ij of a_i = sum_j c_ij v_ij (c_ij <= 0): Morris 1997,
// m_j (mu_i + mu_j) r W'(r) / (rho_i rho_j (r^2 + eta^2)); with several phases Hu & Adams 2006,
// (V_i^2 + V_j^2) / m_i mu~_ij r W'(r) / (r^2 + eta^2), `volumes` = (V_i^2 + V_j^2) / m_i.
// m_i c_ij is symmetric in i and j in both forms.
template <bool multiphase>
inline double viscous_pair_coefficient(const Particles& p, std::size_t i, std::size_t j, double r, double r2,
                                       double dw, double eta2, bool harmonic, double volumes) {
  if constexpr (multiphase) {
    const double mu_ij = harmonic ? 2.0 * p.mu[i] * p.mu[j] / (p.mu[i] + p.mu[j]) : 0.5 * (p.mu[i] + p.mu[j]);
    return volumes * mu_ij * r * dw / (r2 + eta2);
  } else {
    (void)harmonic;
    (void)volumes;
    return p.m[j] * (p.mu[i] + p.mu[j]) * r * dw / (p.rho[i] * p.rho[j] * (r2 + eta2));
  }
}

// The kernel-gradient correction of a viscous pair (Physics::kernel_correction): x_ij . B grad_i W_ij
// over x_ij . grad_i W_ij, e^T B e with e = x_ij / r, B the pair's mean (B_i + B_j) / 2, symmetric
// in i and j; B_i alone for a wall neighbour (walls have none of their own).
inline double correction_factor(const Particles& p, std::size_t i, std::size_t j, double dx, double dy, double r2) {
  double bxx = p.correction_xx[i], bxy = p.correction_xy[i], byy = p.correction_yy[i];
  if (!is_wall(p.kind[j])) {
    bxx = 0.5 * (bxx + p.correction_xx[j]);
    bxy = 0.5 * (bxy + p.correction_xy[j]);
    byy = 0.5 * (byy + p.correction_yy[j]);
  }
  return (bxx * dx * dx + 2.0 * bxy * dx * dy + byy * dy * dy) / r2;
}

// Equation of state (thesis eq. 3.51): p = c^2 rho, or p = c^2 (rho - rho0) + p_b. Where phases of
// different rest density rho0_i meet, each phase has its own sound speed, c_i^2 = c^2 rho0 / rho0_i,
// so that every phase is at the same pressure at its own rest density: p = c^2 rho0 (rho / rho0_i),
// or p = c^2 rho0 (rho - rho0_i) / rho0_i + p_b (identical to the above for a single phase).
inline double pressure(double rho, double rho0_i, double c2, double rho0, double pb, bool absolute) {
  const double c2_i = c2 * (rho0 / rho0_i);
  return absolute ? c2_i * rho : c2_i * (rho - rho0_i) + pb;
}

}  // namespace

Simulation::Simulation(Particles particles, const Physics& physics, const Domain& domain, Membrane membrane)
    : particles_(std::move(particles)),
      physics_(physics),
      domain_(domain),
      neighbours_(domain, checked_support_radius(physics), physics.neighbour_skin * checked_support_radius(physics)),
      row_order_(domain, particle_spacing(particles_, physics)),
      membrane_(std::move(membrane)),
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
  if (!(physics.shifting_coefficient >= 0.0 && physics.shifting_coefficient <= 1.0)) {
    std::ostringstream message;
    message << "shifting_coefficient = " << physics.shifting_coefficient
            << " is not allowed; allowed: 0 <= coefficient <= 1 (0: off)";
    throw std::invalid_argument(message.str());
  }
  if (physics.shifting_coefficient > 0.0 && !membrane_.empty())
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
  multiphase_ = !membrane_.empty();
  {
    std::size_t first = particles_.size();
    for (std::size_t i = 0; i < particles_.size() && !multiphase_; ++i) {
      if (is_wall(particles_.kind[i])) continue;
      if (first == particles_.size()) first = i;
      multiphase_ = particles_.rho0[i] != particles_.rho0[first] || particles_.mu[i] != particles_.mu[first];
    }
  }
  if (has_cell()) {
    ring_particles(particles_, membrane_.size(), ring_);
    membrane_mass_ = particles_.m[ring_[0]];
    for (std::uint32_t i : ring_) membrane_mass_ = std::min(membrane_mass_, particles_.m[i]);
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
  ends_advection_step_ = true;  // the first evaluation is a whole one
  (this->*rates_function_)(0.0);
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!is_wall(particles_.kind[i]))
      max_speed_ = std::max(max_speed_, std::hypot(particles_.vx[i], particles_.vy[i]));
  advection_elapsed_ = 0.0;
  advection_interval_ = advection_interval_now();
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
                        &q.strain_xy, &q.strain_yy, &q.prior_ax, &q.prior_ay, &q.shift_x, &q.shift_y,
                        &q.correction_xx, &q.correction_xy, &q.correction_yy})
    if (a->size() != n) refuse("its particle arrays have different lengths");
  if (q.kind.size() != n || q.id.size() != n || q.ring.size() != n || s.built_x.size() != n || s.built_y.size() != n)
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
  if (has_cell()) ring_particles(particles_, membrane_.size(), ring_);
  if (implicit_viscosity_) {
    if (s.viscous_operator.weight.size() != neighbours_.entries() || s.viscous_operator.wall_diagonal.size() != n)
      refuse("its viscous operator does not fit the neighbour lists");
    viscous_operator_ = s.viscous_operator;
    implicit_viscosity_->restore(particles_, neighbours_, s.implicit_viscosity);
  }
}

// The table of supported combinations: every kernel with every viscous term (Morris explicit or
// implicit, strain rate) and wall model, single- or multiphase. A build with RBC_SPH_POLICIES_ONLY
// (sph/CMakeLists.txt: rbc_sph_poiseuille_policies) holds the Poiseuille scene's policies alone,
// the quintic kernel, explicit Morris viscosity, Morris walls and one phase: what "skip what a
// scene doesn't need" is measured against (tests/benchmarks/policy_cost.cc).
void Simulation::choose_step_functions() {
#ifdef RBC_SPH_POLICIES_ONLY
  if (physics_.kernel != KernelType::quintic_spline || physics_.viscosity != ViscosityForm::morris ||
      implicit_viscosity_ || physics_.wall_model != WallModel::morris || multiphase_)
    throw std::invalid_argument("this build of the SPH core holds only the quintic kernel, explicit Morris "
                                "viscosity, Morris walls and one phase (RBC_SPH_POLICIES_ONLY)");
  density_passes_function_ = &Simulation::density_passes<QuinticSpline, WallModel::morris>;
  step_function_ = &Simulation::step<QuinticSpline, ViscousTerm::morris, WallModel::morris, false>;
  rates_function_ = &Simulation::compute_rates<QuinticSpline, ViscousTerm::morris, WallModel::morris, false>;
  force_passes_function_ = &Simulation::force_passes<QuinticSpline, ViscousTerm::morris, WallModel::morris, false>;
#else
  auto choose_cell = [this](auto kernel_tag, auto viscous_tag, auto wall_tag) {
    using Kernel = decltype(kernel_tag);
    constexpr ViscousTerm viscous = decltype(viscous_tag)::value;
    constexpr WallModel wall = decltype(wall_tag)::value;
    density_passes_function_ = &Simulation::density_passes<Kernel, wall>;
    if (multiphase_) {
      step_function_ = &Simulation::step<Kernel, viscous, wall, true>;
      rates_function_ = &Simulation::compute_rates<Kernel, viscous, wall, true>;
      force_passes_function_ = &Simulation::force_passes<Kernel, viscous, wall, true>;
    } else {
      step_function_ = &Simulation::step<Kernel, viscous, wall, false>;
      rates_function_ = &Simulation::compute_rates<Kernel, viscous, wall, false>;
      force_passes_function_ = &Simulation::force_passes<Kernel, viscous, wall, false>;
    }
  };
  auto choose_wall = [&](auto kernel_tag, auto viscous_tag) {
    switch (physics_.wall_model) {
      case WallModel::dummy:
        choose_cell(kernel_tag, viscous_tag, std::integral_constant<WallModel, WallModel::dummy>{});
        break;
      case WallModel::morris:
        choose_cell(kernel_tag, viscous_tag, std::integral_constant<WallModel, WallModel::morris>{});
        break;
      case WallModel::adami:
        choose_cell(kernel_tag, viscous_tag, std::integral_constant<WallModel, WallModel::adami>{});
        break;
    }
  };
  auto choose_viscosity = [&](auto kernel_tag) {
    if (physics_.viscosity == ViscosityForm::strain_rate)
      choose_wall(kernel_tag, std::integral_constant<ViscousTerm, ViscousTerm::strain_rate>{});
    else if (implicit_viscosity_)
      choose_wall(kernel_tag, std::integral_constant<ViscousTerm, ViscousTerm::implicit_morris>{});
    else
      choose_wall(kernel_tag, std::integral_constant<ViscousTerm, ViscousTerm::morris>{});
  };
  const double h = physics_.smoothing_length;
  switch (physics_.kernel) {
    case KernelType::cubic_spline: choose_viscosity(CubicSpline(h)); break;
    case KernelType::quintic_spline: choose_viscosity(QuinticSpline(h)); break;
    case KernelType::wendland_c2: choose_viscosity(WendlandC2(h)); break;
  }
#endif
}

TimeStepBounds Simulation::time_step_bounds_now() const {
  // With implicit viscosity the viscous bound does not apply; with dual time stepping it bounds
  // the advection step instead (advection_interval_now).
  TimeStepBounds bounds = time_step_bounds(physics_.smoothing_length, max_sound_speed_,
                                           implicit_viscosity_ || dual_ ? 0.0 : max_kinematic_viscosity_,
                                           max_acceleration_, membrane_mass_, membrane_stiffness_);
  bounds.membrane *= physics_.membrane_time_step_factor;
  return bounds;
}

double Simulation::next_time_step() const {
  if (physics_.forced_time_step > 0.0) return physics_.forced_time_step;
  const double dt = physics_.time_step_factor * time_step_bounds_now().smallest();
  // Dual time stepping: an acoustic sub-step never outlasts its advection step.
  return dual_ ? std::min(dt, advection_interval_) : dt;
}

// The advection step (Zhang, Hu & Adams 2017; SPHinXsys's advection criteria): 0.25 h / |v|_max,
// and 0.25 h^2 / nu_max, the bound of a viscous force held over it.
double Simulation::advection_interval_now() const {
  const double h = physics_.smoothing_length;
  double interval = std::numeric_limits<double>::infinity();
  if (max_speed_ > 0.0) interval = 0.25 * h / max_speed_;
  if (max_kinematic_viscosity_ > 0.0) interval = std::min(interval, 0.25 * h * h / max_kinematic_viscosity_);
  // Nothing moves and nothing is viscous: every step ends an advection step until something moves.
  return std::isfinite(interval) ? interval : 0.0;
}

// Whether the step of length dt ends an advection step: the last step of advance_to, or the one
// after which another step would overrun the advection step.
bool Simulation::advection_step_ends(double dt) const {
  return last_step_ || advection_elapsed_ + 2.0 * dt > advection_interval_ * (1.0 + 1e-12);
}

void Simulation::end_advection_step() {
  ++advection_steps_;
  advection_elapsed_ = 0.0;
  advection_interval_ = advection_interval_now();
}

void Simulation::advance_to(double t_end, const std::function<void(const Simulation&)>& after_step) {
  while (time_ < t_end) {
    double dt = next_time_step();
    // Land exactly on t_end; avoid a sliver of a last step by splitting the remainder in two. A
    // remainder within a few rounding units of t_end over the step is the last step: the clock
    // that sums a million steps carries a rounding error of that size.
    const double remaining = t_end - time_;
    const bool last = remaining <= dt * (1.0 + 1e-12) + 16.0 * std::numeric_limits<double>::epsilon() * t_end;
    if (last) dt = remaining;
    else if (remaining < 2.0 * dt) dt = 0.5 * remaining;
    // The clock after the step, summed with Kahan's compensation, so that a million steps leave it
    // within a rounding unit or two of the sum of their lengths.
    const double increment = dt - time_error_;
    const double next = time_ + increment;
    step_end_time_ = last ? t_end : next;
    last_step_ = last;
    stability_scanned_ = false;
    (this->*step_function_)(dt);
    time_error_ = last ? 0.0 : (next - time_) - increment;
    time_ = step_end_time_;
    ++steps_;
    check_stability();
    if (has_cell() && physics_.membrane_check_interval > 0 && steps_ % physics_.membrane_check_interval == 0)
      check_membrane();
    if (after_step) after_step(*this);
  }
}

// Kick-drift-kick; with implicit viscosity each kick is a theta step of the viscous term with the
// other accelerations as a source (implicit_viscosity.h), at the positions of its end of the step.
// With dual time stepping a step that does not end its advection step is an acoustic sub-step
// (acoustic_rates).
template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
void Simulation::step(double dt) {
  constexpr bool implicit = viscous == ViscousTerm::implicit_morris;
  ends_advection_step_ = advection_step_ends(dt);
  bool moved;  // the particles have moved apart by the Verlet skin: a new neighbour search is due
  if constexpr (implicit) {
    implicit_kick(0.5 * dt);
    moved = kick_and_drift(0.0, dt);
  } else {
    moved = kick_and_drift(0.5 * dt, dt);
  }
  update_neighbours(moved);
  rates_time_ = step_end_time_;
  if (dual_ && !ends_advection_step_) acoustic_rates<Kernel, wall, multiphase>(dt);
  else compute_rates<Kernel, viscous, wall, multiphase>(dt);
  implicit ? implicit_kick(0.5 * dt) : kick(0.5 * dt);
  if (ends_advection_step_) end_advection_step();
  else advection_elapsed_ += dt;
}

// Every rate: the density by its form, at the end of an advection step the regularity pass
// (kernel correction, shifting), the accelerations.
template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
void Simulation::compute_rates(double dt) {
  density_passes<Kernel, wall>(dt, physics_.density);
  if (ends_advection_step_ && (physics_.kernel_correction || physics_.shifting_coefficient > 0.0))
    regularity_pass<Kernel>();
  force_passes<Kernel, viscous, wall, multiphase>();
}

// An acoustic sub-step's rates (dual time stepping): the density by the continuity equation, the
// walls' states, pressure, body force and membrane forces; the viscous acceleration is held.
template <class Kernel, WallModel wall, bool multiphase>
void Simulation::acoustic_rates(double dt) {
  density_passes<Kernel, wall>(dt, DensityForm::continuity);
  momentum_pass<Kernel, ViscousTerm::none, wall, multiphase>();
  if constexpr (multiphase) {
    if (has_cell()) membrane_pass();
  }
}

// Density and pressure (density_pass), and the walls' states from them.
template <class Kernel, WallModel wall>
void Simulation::density_passes(double dt, DensityForm form) {
  density_pass<Kernel>(dt, form);
  if constexpr (wall == WallModel::adami) adami_wall_states<Kernel>();
}

// Accelerations: strain rates first for that viscosity form, the pair loop, the membrane laws.
template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
void Simulation::force_passes() {
  if constexpr (viscous == ViscousTerm::strain_rate) strain_rate_pass<Kernel, wall>();
  momentum_pass<Kernel, viscous, wall, multiphase>();
  if constexpr (multiphase) {
    if (has_cell()) membrane_pass();
  }
}

void Simulation::run_neighbour_search() {
  neighbours_.bin(particles_.x, particles_.y);
  neighbours_.build(particles_.x, particles_.y);
}
void Simulation::run_density_passes() { (this->*density_passes_function_)(0.0, physics_.density); }
void Simulation::run_force_passes() { (this->*force_passes_function_)(); }

// A kick with implicit viscosity: the theta scheme of implicit_viscosity.h over tau.
void Simulation::implicit_kick(double tau) {
  if (!implicit_viscosity_->kick(particles_, neighbours_, viscous_operator_, tau)) {
    std::ostringstream message;
    message << "implicit viscosity: the conjugate gradients did not reach the tolerance "
            << physics_.implicit_viscosity_tolerance << " in " << physics_.implicit_viscosity_max_iterations
            << " iterations at t = " << time_ << " s (relative residual " << implicit_viscosity_->last_error()
            << ")";
    throw InstabilityError(message.str());
  }
}

// The last kick of an explicit step; with dual time stepping the kicks add the held viscous
// acceleration (prior_ax) to the rest. The run-time checks' scan of the step's end state shares
// its sweep (check_stability).
void Simulation::kick(double half_dt) {
  Particles& p = particles_;
  const std::size_t n = p.size();
  const bool dual = dual_;
  std::size_t first_nonfinite = n, first_outside = n, first_fast = n, first_dense = n;
#pragma omp parallel reduction(min : first_nonfinite, first_outside, first_fast, first_dense)
  partitions_.kick.for_each(n, [&](std::size_t i) {
    if (is_wall(p.kind[i])) return;
    p.vx[i] += half_dt * (dual ? p.ax[i] + p.prior_ax[i] : p.ax[i]);
    p.vy[i] += half_dt * (dual ? p.ay[i] + p.prior_ay[i] : p.ay[i]);
    scan_stability(i, first_nonfinite, first_outside, first_fast, first_dense);
  });
  stability_scan_ = {first_nonfinite, first_outside, first_fast, first_dense};
  stability_scanned_ = true;
}

// The first kick and the drift in one sweep (one thread team instead of three with the rebuild
// test); returns whether the particles have moved apart far enough for a new search
// (NeighbourList::needs_rebuild).
// A pending particle shift (shifting_coefficient) is added to the drift once. Also records the
// largest speed, which sets the next advection step.
bool Simulation::kick_and_drift(double half_dt, double dt) {
  Particles& p = particles_;
  const std::size_t n = p.size();
  const bool dual = dual_, shifting = physics_.shifting_coefficient > 0.0;
  const double infinity = std::numeric_limits<double>::infinity();
  double lo_x = infinity, hi_x = -infinity, lo_y = infinity, hi_y = -infinity;  // the displacements' box
  double max_v2 = 0.0;
#pragma omp parallel reduction(min : lo_x, lo_y) reduction(max : hi_x, hi_y, max_v2)
  partitions_.kick_and_drift.for_each(n, [&](std::size_t i) {
    if (!is_wall(p.kind[i])) {
      p.vx[i] += half_dt * (dual ? p.ax[i] + p.prior_ax[i] : p.ax[i]);
      p.vy[i] += half_dt * (dual ? p.ay[i] + p.prior_ay[i] : p.ay[i]);
      max_v2 = std::max(max_v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    }
    // XSPH (thesis eq. 3.52): dx/dt = v + dv_XSPH; walls move with their own velocity.
    double x = p.x[i] + dt * (p.vx[i] + p.xsph_vx[i]), y = p.y[i] + dt * (p.vy[i] + p.xsph_vy[i]);
    if (shifting) {
      x += p.shift_x[i];
      y += p.shift_y[i];
      p.shift_x[i] = p.shift_y[i] = 0.0;
    }
    p.x[i] = domain_.wrap_x(x);
    p.y[i] = domain_.wrap_y(y);
    neighbours_.extend_displacement_box(i, p.x[i], p.y[i], lo_x, hi_x, lo_y, hi_y);
  });
  max_speed_ = std::sqrt(max_v2);
  return neighbours_.displacements_exceed_skin(lo_x, hi_x, lo_y, hi_y);
}

// A new neighbour search only when the particles have moved apart by the skin (kick_and_drift);
// every few searches the particles are also put back in row order (RowOrder: neighbours near in
// memory, and neighbourhoods walked alike from one particle to the next).
void Simulation::update_neighbours(bool due) {
  if (!due) return;
  neighbours_.bin(particles_.x, particles_.y);
  if (physics_.reorder_interval > 0 && neighbours_.builds() % physics_.reorder_interval == 0) {
    particles_.permute(row_order_.order(particles_.x, particles_.y), scratch_);
    neighbours_.bin(particles_.x, particles_.y);
    if (has_cell()) ring_particles(particles_, membrane_.size(), ring_);
  }
  neighbours_.build(particles_.x, particles_.y);
}

// Density (docs/physics.md section 1). Summation forms: thesis eq. 3.42 and 3.43, Hu & Adams 2006;
// continuity, thesis eq. 3.45, integrated as rho^{n+1} = rho^n + dt (d rho/dt)(x^{n+1}, v^{n+1/2});
// number_density_continuity integrates the number density's own rate, m_i sum_j v_ij . grad_i W_ij,
// which across phases of different rest density carries no spurious rate from the density jump.
// With Adami walls the wall densities come from the wall pressure instead (adami_wall_states).
// `form` is the run's density form, or continuity in dual time stepping's acoustic sub-steps: for
// a run whose form is the number density (or its continuity), the rate of that, d rho_i/dt = m_i sum_j
// v_ij . grad_i W_ij.
// With riemann_dissipation (density or full) the continuity rate adds the Riemann solver's
// acoustic diffusion, rho_i / c sum_j V_j (p_i - p_j) W'(r_ij) / rho0_ij over the fluid neighbours
// (Zhang, Hu & Adams 2017).
template <class Kernel>
void Simulation::density_pass(double dt, DensityForm form) {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double w0 = kernel.value(0.0);
  const std::size_t n = p.size();
  const bool number_density_rate =
      physics_.density == DensityForm::number_density || physics_.density == DensityForm::number_density_continuity;
  const bool skip_walls = physics_.wall_model == WallModel::adami;
  const double c2 = physics_.sound_speed * physics_.sound_speed;
  const double rho0 = physics_.reference_density, pb = physics_.background_pressure;
  const bool absolute = physics_.equation_of_state == EquationOfState::absolute;
  const double sound_speed = physics_.sound_speed;
  const bool riemann = physics_.riemann_dissipation != RiemannDissipation::none && is_continuity(form);
  // The new density and, from it, the pressure. The normalised summation and the Riemann
  // solver's diffusion read their neighbours' densities and pressures: they keep their results
  // apart (drho) until every particle has its sum.
  const bool reads_densities = form == DensityForm::normalised_summation || riemann;
  auto set_density = [&](std::size_t i, double value) {
    if (is_continuity(form)) p.rho[i] += dt * value;
    else p.rho[i] = value;
    p.p[i] = pressure(p.rho[i], p.rho0[i], c2, rho0, pb, absolute);
  };
#pragma omp parallel
  partitions_.density.for_each(n, [&](std::size_t i) {
    if (skip_walls && is_wall(p.kind[i])) return;
    double sum = 0.0, volume_sum = 0.0;
    switch (form) {
      case DensityForm::summation:
        sum = p.m[i] * w0;
        neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double, double, double r2) {
          sum += p.m[j] * kernel.value(std::sqrt(r2));
        });
        set_density(i, sum);
        break;
      case DensityForm::number_density:
        sum = w0;
        neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t, double, double, double r2) {
          sum += kernel.value(std::sqrt(r2));
        });
        set_density(i, p.m[i] * sum);
        break;
      case DensityForm::normalised_summation:
        sum = p.m[i] * w0;
        volume_sum = p.m[i] / p.rho[i] * w0;
        neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double, double, double r2) {
          const double w = kernel.value(std::sqrt(r2));
          sum += p.m[j] * w;
          volume_sum += p.m[j] / p.rho[j] * w;
        });
        p.drho[i] = sum / volume_sum;
        break;
      case DensityForm::continuity:
      case DensityForm::number_density_continuity: {
        double diffusion = 0.0;  // Riemann dissipation: sum_j V_j (p_i - p_j) W'_ij / rho0_ij
        neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
          const double r = std::sqrt(r2);
          const double dw = kernel.derivative(r);
          const double f = dw / r;  // grad_i W_ij = (x_ij / r) W'(r)
          const double rate = ((p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy) * f;
          sum += number_density_rate ? rate : p.m[j] * rate;
          if (riemann && !is_wall(p.kind[j]))  // walls' states are boundary conditions, not a Riemann problem
            diffusion += p.m[j] / p.rho[j] * (p.p[i] - p.p[j]) / (0.5 * (p.rho0[i] + p.rho0[j])) * dw;
        });
        p.drho[i] = number_density_rate ? p.m[i] * sum : sum;
        if (riemann) p.drho[i] += p.rho[i] * diffusion / sound_speed;  // the Riemann solver's u* jump
        if (!reads_densities) set_density(i, p.drho[i]);
        break;
      }
    }
  });
  if (reads_densities) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (!(skip_walls && is_wall(p.kind[i]))) set_density(i, p.drho[i]);
  }
}

// Once per advection step, from the moments of every particle's neighbourhood (walls included),
// V_j = m_j / rho_j: the kernel-gradient correction B_i = M_i^-1, M_i = sum_j V_j x_ji (x)
// grad_i W_ij = -sum_j V_j x_ij x_ij^T W'(r) / r (Bonet & Lok 1999; the identity where M_i is
// near singular), and the particle shift dr_i = -C h^2 sum_j V_j grad_i W_ij (Xu et al. 2009,
// Lind et al. 2012), at most 0.1 h, which the next drift adds: where the particles are uniform
// the sum vanishes; it points toward the denser side, and the shift away from it.
template <class Kernel>
void Simulation::regularity_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double h = physics_.smoothing_length;
  const bool correct = physics_.kernel_correction;
  const double shift = physics_.shifting_coefficient * h * h, max_shift = 0.1 * h;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.regularity.for_each(n, [&](std::size_t i) {
    if (is_wall(p.kind[i])) return;
    double mxx = 0.0, mxy = 0.0, myy = 0.0, gx = 0.0, gy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double f = p.m[j] / p.rho[j] * kernel.derivative(r) / r;  // V_j grad_i W_ij = (dx, dy) f
      mxx -= f * dx * dx;
      mxy -= f * dx * dy;
      myy -= f * dy * dy;
      gx += f * dx;
      gy += f * dy;
    });
    if (correct) {
      const double det = mxx * myy - mxy * mxy, trace = mxx + myy;
      if (det > 1e-2 * trace * trace) {  // condition number below about 100
        p.correction_xx[i] = myy / det;
        p.correction_xy[i] = -mxy / det;
        p.correction_yy[i] = mxx / det;
      } else {
        p.correction_xx[i] = p.correction_yy[i] = 1.0;
        p.correction_xy[i] = 0.0;
      }
    }
    if (shift > 0.0) {
      double sx = -shift * gx, sy = -shift * gy;
      const double length = std::hypot(sx, sy);
      if (length > max_shift) {
        sx *= max_shift / length;
        sy *= max_shift / length;
      }
      p.shift_x[i] = sx;
      p.shift_y[i] = sy;
    }
  });
}

// Adami, Hu & Adams 2012 (section 2.3): wall pressure from the Shepard-weighted fluid
// pressure plus the body-force term, p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] /
// sum_f W_wf; wall density from the inverse equation of state; the wall velocity seen by the
// viscous term 2 v_w - v~, v~ = sum_f v_f W_wf / sum_f W_wf.
template <class Kernel>
void Simulation::adami_wall_states() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double c2 = physics_.sound_speed * physics_.sound_speed;
  const double rho0 = physics_.reference_density, pb = physics_.background_pressure;
  const bool absolute = physics_.equation_of_state == EquationOfState::absolute;
  const double force_factor = physics_.body_force.factor(rates_time_);
  const double gx = physics_.body_force.x * force_factor, gy = physics_.body_force.y * force_factor;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.wall_states.for_each(n, [&](std::size_t i) {
    if (!is_wall(p.kind[i])) return;
    double sum_w = 0.0, sum_pw = 0.0, sum_rx = 0.0, sum_ry = 0.0, sum_vx = 0.0, sum_vy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      if (is_wall(p.kind[j])) return;
      const double w = kernel.value(std::sqrt(r2));
      sum_w += w;
      sum_pw += p.p[j] * w;
      sum_rx += p.rho[j] * dx * w;
      sum_ry += p.rho[j] * dy * w;
      sum_vx += p.vx[j] * w;
      sum_vy += p.vy[j] * w;
    });
    if (sum_w > 0.0) {
      // The walls move at constant velocity here, so a_w = 0.
      p.p[i] = (sum_pw + gx * sum_rx + gy * sum_ry) / sum_w;
      p.ghost_vx[i] = 2.0 * p.vx[i] - sum_vx / sum_w;
      p.ghost_vy[i] = 2.0 * p.vy[i] - sum_vy / sum_w;
    } else {
      p.p[i] = absolute ? c2 * rho0 : pb;
      p.ghost_vx[i] = p.vx[i];
      p.ghost_vy[i] = p.vy[i];
    }
    p.rho[i] = absolute ? p.p[i] / c2 : rho0 + (p.p[i] - pb) / c2;
  });
}

// Deviatoric strain rate (thesis eq. 3.49-3.50, Liu & Liu 2003 eq. 4.46 in 2D):
// eps^{ab}_i = L^{ab} + L^{ba} - delta^{ab} (L^{xx} + L^{yy}), L^{ab} = sum_j (m_j / rho_j) v_ji^a
// d W_ij / d x_i^b, with the wall model's velocities for wall neighbours.
template <class Kernel, WallModel wall>
void Simulation::strain_rate_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double beta_max = physics_.morris_beta_max;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.strain_rate.for_each(n, [&](std::size_t i) {
    double lxx = 0.0, lxy = 0.0, lyx = 0.0, lyy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double f = p.m[j] / p.rho[j] * kernel.derivative(r) / r;
      double vx, vy;
      viscous_velocity_difference<wall>(p, i, j, dx, dy, beta_max, vx, vy);
      // v_ji = -v_ij
      lxx -= vx * dx * f;
      lxy -= vx * dy * f;
      lyx -= vy * dx * f;
      lyy -= vy * dy * f;
    });
    p.strain_xx[i] = lxx - lyy;
    p.strain_yy[i] = lyy - lxx;
    p.strain_xy[i] = lxy + lyx;
  });
}

// Momentum (thesis eq. 3.47; Morris 1997) for every particle but the walls:
// dv_i/dt = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij + viscous_i + F(t);
// with XSPH (thesis eq. 3.52, with v_ij: the thesis' x_ij is a typo) alongside.
// With several phases, the multiphase form of Hu & Adams 2006 (eq. 8 there), V_i = m_i / rho_i:
// dv_i/dt = 1/m_i sum_j (V_i^2 + V_j^2) [-p~_ij grad_i W_ij + mu~_ij (x_ij . grad_i W_ij)
//           / (r^2 + eta^2) v_ij], p~_ij = (rho_j p_i + rho_i p_j) / (rho_i + rho_j),
// mu~_ij the interface viscosity; it reduces to the form above for a single phase, and a uniform
// pressure exerts no force across a density jump. Membrane particles also repel every particle
// within r0 that is not their ring neighbour (membrane.h). riemann_dissipation = full adds the
// Riemann solver's dissipative pressure to each pair's (physics.h). With dual time stepping the viscous
// part goes to prior_ax, held over the advection step; ViscousTerm::none leaves it out.
template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
void Simulation::momentum_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double eta2 = physics_.viscous_regularisation * physics_.smoothing_length * physics_.smoothing_length;
  const double beta_max = physics_.morris_beta_max;
  const double xsph = physics_.xsph_epsilon;
  const double force_factor = physics_.body_force.factor(rates_time_);
  const double fx = physics_.body_force.x * force_factor, fy = physics_.body_force.y * force_factor;
  const bool per_unit_volume = physics_.body_force.per_unit_volume;
  const double rho0 = physics_.reference_density;
  const bool harmonic = physics_.interface_viscosity == InterfaceViscosity::harmonic;
  const double repulsion = membrane_.laws.repulsion_strength, r0 = membrane_.laws.repulsion_range;
  const std::int32_t ring_size = static_cast<std::int32_t>(membrane_.size());
  const std::size_t n = p.size();
  constexpr bool implicit = viscous == ViscousTerm::implicit_morris;
  constexpr bool viscous_in_sum = viscous == ViscousTerm::morris || viscous == ViscousTerm::strain_rate;
  const bool dual = dual_, correct = physics_.kernel_correction;
  const bool riemann = physics_.riemann_dissipation == RiemannDissipation::full;
  const double sound_speed = physics_.sound_speed;
  ViscousOperator& op = viscous_operator_;
  if constexpr (implicit) op.resize(n, neighbours_.entries());
  const double radius2 = neighbours_.radius_squared();
  std::uint64_t pairs = 0;
  double max_a2 = 0.0;
#pragma omp parallel reduction(+ : pairs) reduction(max : max_a2)
  partitions_.momentum.for_each(n, [&](std::size_t i) {
    if (is_wall(p.kind[i])) return;
    const double pi_over_rho2 = p.p[i] / (p.rho[i] * p.rho[i]);
    const double v_i = p.m[i] / p.rho[i], inv_m_i = 1.0 / p.m[i];
    const bool membrane_i = multiphase && p.kind[i] == Kind::membrane;
    double ax = 0.0, ay = 0.0, xsph_x = 0.0, xsph_y = 0.0;
    double viscous_x = 0.0, viscous_y = 0.0;
    double wall_diagonal = 0.0, wall_source_x = 0.0, wall_source_y = 0.0;  // implicit viscosity
    std::uint64_t my_pairs = 0;
    auto pair = [&](std::uint32_t k, std::uint32_t j, double dx, double dy, double r2) {
      ++my_pairs;
      const double r = std::sqrt(r2);
      const double dw = kernel.derivative(r);
      const double f = dw / r;  // grad_i W_ij = (dx, dy) f
      double volumes = 0.0;     // (V_i^2 + V_j^2) / m_i, the multiphase weight
      // The Riemann solver's dissipative pressure between approaching particles (Zhang, Hu & Adams
      // 2017, with their low-dissipation limiter): rho0_ij w min(3 w, c), w = -v_ij . x_ij / r.
      double dissipation = 0.0;
      if (riemann) {
        const double w = -((p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy) / r;
        if (w > 0.0) dissipation = 0.5 * (p.rho0[i] + p.rho0[j]) * w * std::min(3.0 * w, sound_speed);
      }
      if constexpr (multiphase) {
        const double v_j = p.m[j] / p.rho[j];
        volumes = (v_i * v_i + v_j * v_j) * inv_m_i;
        const double p_ij = (p.rho[j] * p.p[i] + p.rho[i] * p.p[j]) / (p.rho[i] + p.rho[j]) + dissipation;
        ax -= volumes * p_ij * f * dx;
        ay -= volumes * p_ij * f * dy;
        // Membrane repulsion, F_ij = D [(r0/r)^12 - (r0/r)^4] x_ij / r^2 (thesis eq. 3.53).
        if ((membrane_i || p.kind[j] == Kind::membrane) && r < r0) {
          bool neighbours_on_ring = false;
          if (membrane_i && p.kind[j] == Kind::membrane) {
            const std::int32_t d = std::abs(p.ring[i] - p.ring[j]);
            neighbours_on_ring = d == 1 || d == ring_size - 1;
          }
          if (!neighbours_on_ring) {
            const double s2 = r0 * r0 / r2, s4 = s2 * s2;
            const double push = repulsion * (s4 * s4 * s4 - s4) / r2 * inv_m_i;
            ax += push * dx;
            ay += push * dy;
          }
        }
      } else {
        double pressure = -p.m[j] * (pi_over_rho2 + p.p[j] / (p.rho[j] * p.rho[j])) * f;
        if (riemann) pressure -= p.m[j] * 2.0 * dissipation / (p.rho[i] * p.rho[j]) * f;
        ax += pressure * dx;
        ay += pressure * dy;
      }
      if constexpr (viscous == ViscousTerm::morris) {
        // Morris 1997: m_j (mu_i + mu_j) x_ij . grad_i W_ij / (rho_i rho_j (r^2 + eta^2)) v_ij
        double vx, vy;
        viscous_velocity_difference<wall>(p, i, j, dx, dy, beta_max, vx, vy);
        double coefficient = viscous_pair_coefficient<multiphase>(p, i, j, r, r2, dw, eta2, harmonic, volumes);
        if (correct) coefficient *= correction_factor(p, i, j, dx, dy, r2);
        viscous_x += coefficient * vx;
        viscous_y += coefficient * vy;
      } else if constexpr (viscous == ViscousTerm::strain_rate) {
        // Thesis eq. 3.47-3.48: sum_j m_j (mu_i eps_i / rho_i^2 + mu_j eps_j / rho_j^2) . grad_i W_ij
        const double si = p.mu[i] / (p.rho[i] * p.rho[i]), sj = p.mu[j] / (p.rho[j] * p.rho[j]);
        const double sxx = si * p.strain_xx[i] + sj * p.strain_xx[j];
        const double sxy = si * p.strain_xy[i] + sj * p.strain_xy[j];
        const double syy = si * p.strain_yy[i] + sj * p.strain_yy[j];
        viscous_x += p.m[j] * (sxx * dx + sxy * dy) * f;
        viscous_y += p.m[j] * (sxy * dx + syy * dy) * f;
      } else if constexpr (implicit) {
        // Implicit: not in the sum, but the pair's part of the viscous operator (implicit_viscosity.h)
        // at these positions: w_ij = -m_i c_ij for a neighbour that is not a wall; a wall neighbour
        // adds -m_i c_ij (beta_ij v_i - g_ij) with beta = 1, g = v_j (dummy walls), beta = 1,
        // g = 2 v_w - v~ (Adami: v~ of this step, so the extrapolation lags the solve by a half
        // step), or Morris 1997's beta and g = beta v_w (Morris walls).
        double w = -p.m[i] * viscous_pair_coefficient<multiphase>(p, i, j, r, r2, dw, eta2, harmonic, volumes);
        if (correct) w *= correction_factor(p, i, j, dx, dy, r2);
        if (!is_wall(p.kind[j])) {
          op.weight[k] = w;
        } else if constexpr (wall == WallModel::morris) {
          const double beta = morris_wall_factor(p, j, dx, dy, beta_max);
          wall_diagonal += w * beta;
          wall_source_x += w * beta * p.vx[j];
          wall_source_y += w * beta * p.vy[j];
        } else {
          const double gx = wall == WallModel::adami ? p.ghost_vx[j] : p.vx[j];
          const double gy = wall == WallModel::adami ? p.ghost_vy[j] : p.vy[j];
          wall_diagonal += w;
          wall_source_x += w * gx;
          wall_source_y += w * gy;
        }
      }
      if (xsph > 0.0) {
        const double w = p.m[j] / p.rho[j] * kernel.value(r);
        xsph_x -= w * (p.vx[i] - p.vx[j]);
        xsph_y -= w * (p.vy[i] - p.vy[j]);
      }
    };
    if constexpr (implicit) {
      // Every list entry, so that the operator's weights are indexed like the list.
      neighbours_.for_each_entry(i, p.x, p.y, [&](std::uint32_t k, std::uint32_t j, double dx, double dy, double r2) {
        op.weight[k] = 0.0;
        if (r2 < radius2) pair(k, j, dx, dy, r2);
      });
      op.wall_diagonal[i] = wall_diagonal;
      op.wall_source_x[i] = wall_source_x;
      op.wall_source_y[i] = wall_source_y;
    } else {
      (void)radius2;
      neighbours_.for_each_neighbour(i, p.x, p.y,
                                     [&](std::uint32_t j, double dx, double dy, double r2) { pair(0, j, dx, dy, r2); });
    }
    // The body force: the same acceleration for every phase, or the same force per unit volume.
    const double force_scale = multiphase && per_unit_volume ? rho0 / p.rho0[i] : 1.0;
    ax += fx * force_scale;
    ay += fy * force_scale;
    if (viscous_in_sum && dual) {
      p.prior_ax[i] = viscous_x;
      p.prior_ay[i] = viscous_y;
    } else {
      ax += viscous_x;
      ay += viscous_y;
    }
    p.ax[i] = ax;
    p.ay[i] = ay;
    p.xsph_vx[i] = xsph * xsph_x;
    p.xsph_vy[i] = xsph * xsph_y;
    pairs += my_pairs;
    const double total_x = dual ? ax + p.prior_ax[i] : ax, total_y = dual ? ay + p.prior_ay[i] : ay;
    max_a2 = std::max(max_a2, total_x * total_x + total_y * total_y);
  });
  pair_interactions_ += pairs;
  max_acceleration_ = std::max(std::sqrt(max_a2), physics_.body_force.magnitude_bound());
}

// The membrane laws (membrane.h) on the ring particles, after the fluid forces; their stiffness
// bounds the next time step.
void Simulation::membrane_pass() {
  membrane_stiffness_ = add_membrane_forces(particles_, ring_, membrane_, domain_);
  double max_a2 = 0.0;
  for (std::uint32_t i : ring_)
    max_a2 = std::max(max_a2, particles_.ax[i] * particles_.ax[i] + particles_.ay[i] * particles_.ay[i]);
  max_acceleration_ = std::max(max_acceleration_, std::sqrt(max_a2));
}

Contour Simulation::membrane_contour() const {
  return has_cell() ? sph::membrane_contour(particles_, ring_, domain_) : Contour{};
}

// One fluid particle's run-time checks: lowers the first failing index of the check it fails.
void Simulation::scan_stability(std::size_t i, std::size_t& first_nonfinite, std::size_t& first_outside,
                                std::size_t& first_fast, std::size_t& first_dense) const {
  const Particles& p = particles_;
  const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  if (!(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(v2) && std::isfinite(p.rho[i])))
    first_nonfinite = std::min(first_nonfinite, i);
  else if (!domain_.periodic_y && (p.y[i] < domain_.y_min || p.y[i] > domain_.y_max))
    first_outside = std::min(first_outside, i);
  else if (v2 > physics_.speed_limit * physics_.speed_limit)
    first_fast = std::min(first_fast, i);
  else if (std::abs(p.rho[i] / p.rho0[i] - 1.0) > physics_.density_deviation_limit)
    first_dense = std::min(first_dense, i);
}

// Run-time checks (docs/architecture.md, exit code 3): every fluid particle finite, inside the domain,
// slower than the speed limit and within the density deviation limit. A failure names the check
// of the root cause first: a non-finite value before a particle out of the domain, before a
// speed, before a density (a particle gone wrong disturbs the densities of its neighbours, which
// may come earlier in the arrays). An explicit step's last kick scans in its own sweep
// (scan_stability); other steps scan here.
void Simulation::check_stability() const {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  std::size_t first_nonfinite = n, first_outside = n, first_fast = n, first_dense = n;
  if (stability_scanned_) {
    first_nonfinite = stability_scan_.first_nonfinite;
    first_outside = stability_scan_.first_outside;
    first_fast = stability_scan_.first_fast;
    first_dense = stability_scan_.first_dense;
  } else {
#pragma omp parallel for schedule(static) reduction(min : first_nonfinite, first_outside, first_fast, first_dense)
    for (std::size_t i = 0; i < n; ++i)
      if (!is_wall(p.kind[i])) scan_stability(i, first_nonfinite, first_outside, first_fast, first_dense);
  }
  if (first_nonfinite == n && first_outside == n && first_fast == n && first_dense == n) return;
  std::ostringstream check;
  std::size_t i = n;
  if (first_nonfinite < n) {
    i = first_nonfinite;
    check << "non-finite value (position, velocity or density)";
  } else if (first_outside < n) {
    i = first_outside;
    check << "particle outside the domain (through a wall)";
  } else if (first_fast < n) {
    i = first_fast;
    check << "speed " << std::hypot(p.vx[i], p.vy[i]) << " m/s above the limit " << physics_.speed_limit << " m/s";
  } else {
    i = first_dense;
    check << "density " << p.rho[i] << " kg/m^3 deviates from its phase's rest density " << p.rho0[i]
          << " by more than " << 100.0 * physics_.density_deviation_limit << "%";
  }
  std::ostringstream where;
  where << " at t = " << time_ << " s (step " << steps_ << "), particle id " << p.id[i] << " at (x, y) = ("
        << p.x[i] << ", " << p.y[i] << ") m";
  throw InstabilityError("unstable: " + check.str() + where.str());
}

}  // namespace sph

namespace sph {

// The membrane checks (docs/physics.md section 3; exit code 3): the ring must not cross itself and no
// particle may be on the wrong side of it.
void Simulation::check_membrane() const {
  const Contour contour = membrane_contour();
  std::ostringstream where;
  where << " at t = " << time_ << " s (step " << steps_ << ")";
  std::size_t a = 0, b = 0;
  if (contour.self_intersects(&a, &b)) {
    std::ostringstream message;
    message << "unstable: the membrane crosses itself (edges from ring positions " << a << " and " << b
            << ", near (x, y) = (" << particles_.x[ring_[a]] << ", " << particles_.y[ring_[a]] << ") m)"
            << where.str();
    throw InstabilityError(message.str());
  }
  const LeakCount leaks = leaked_particles(particles_, contour, domain_);
  if (leaks.count > 0) {
    std::ostringstream message;
    message << "unstable: " << leaks.count << " particle(s) leaked through the membrane, the first id "
            << leaks.first_id << " at (x, y) = (" << leaks.first_x << ", " << leaks.first_y << ") m"
            << where.str();
    throw InstabilityError(message.str());
  }
}

}  // namespace sph
