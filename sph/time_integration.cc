// The time loop of the SPH core (docs/physics.md section 1, "Time stepping"): the step's length
// from the stability bounds, kick-drift-kick with its passes in order, implicit viscosity's kicks,
// dual time stepping's acoustic sub-steps and advection steps, and the table of the physics
// combinations the step is compiled for.
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph {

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
    // A non-finite velocity or acceleration makes the system's right-hand side non-finite: name
    // that particle, the cause.
    const Particles& p = particles_;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!is_wall(p.kind[i]) &&
          !(std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]) && std::isfinite(p.ax[i]) && std::isfinite(p.ay[i]))) {
        message << ": the velocity or acceleration of particle id " << p.id[i] << " at (x, y) = (" << p.x[i] << ", "
                << p.y[i] << ") m is not finite";
        break;
      }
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
// A pending particle shift (shifting_coefficient) is added to the drift once, with its velocity correction. Also records the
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
      p.vx[i] += p.shift_vx[i];  // the velocity of the place it moves to (regularity_pass)
      p.vy[i] += p.shift_vy[i];
      p.shift_x[i] = p.shift_y[i] = p.shift_vx[i] = p.shift_vy[i] = 0.0;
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
    if (has_cell()) find_rings();
  }
  neighbours_.build(particles_.x, particles_.y);
}

}  // namespace sph
