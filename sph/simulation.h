// Weakly compressible SPH (Morris, Fox & Zhu 1997; docs/physics.md section 1) advanced in time by
// kick-drift-kick. The public face is advance_to(); one step is
//
//   v^{n+1/2} = v^n + dt/2 a^n                        (kick)
//   x^{n+1}   = x^n + dt (v^{n+1/2} + dv_XSPH)         (drift; walls move with their velocity)
//   rho^{n+1} from the density form, p^{n+1} from the equation of state
//   wall states (Adami), strain rates (strain-rate viscosity)
//   a^{n+1}   = momentum equation (thesis eq. 3.47) at x^{n+1}, v^{n+1/2}
//   v^{n+1}   = v^{n+1/2} + dt/2 a^{n+1}                (kick)
//
// With implicit viscosity (Physics::viscous_integration) each kick takes the viscous term by a
// theta scheme with the other accelerations as a source (implicit_viscosity.h), and the step is
// no longer bound by h^2 / nu.
//
// With dual time stepping (Physics::time_stepping; Zhang, Hu & Adams 2017) the steps above are
// acoustic sub-steps of an advection step of 0.25 min(h / |v|_max, h^2 / nu_max): the last
// sub-step of each advection step evaluates everything (the density by its form, the viscous
// acceleration, which is then held as Particles::prior_ax over the next advection step); the
// others only the density by the continuity equation, the pressure, body force and membrane
// forces. The kernel correction and particle shifting are evaluated once per advection step in
// either mode.
//
// The kernel, the viscosity form, the wall model and whether the scene has several phases are
// template parameters of the step, chosen once in the constructor; the other options are whole
// passes that run or not. A scene with several phases (a cell: a membrane ring between plasma and
// cytoplasm, docs/physics.md section 3; or fluid layers of different density or viscosity) takes the
// multiphase momentum equation of Hu & Adams 2006; with a cell also the membrane repulsion in the
// pair loop and the membrane-law forces after it. A single-phase scene pays for none of it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "cell_list.h"
#include "implicit_viscosity.h"
#include "membrane.h"
#include "neighbour_list.h"
#include "particle_order.h"
#include "particles.h"
#include "physics.h"
#include "work_partition.h"

namespace sph {

// The run became unstable (docs/architecture.md: exit code 3). what() says which check, when, where.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The viscous term a step evaluates in its pair loop: Morris 1997, the strain-rate form, Morris
// integrated implicitly after the pair loop (only its operator is built), or none (the acoustic
// sub-steps of dual time stepping, which hold the viscous acceleration of the advection step).
enum class ViscousTerm { morris, strain_rate, implicit_morris, none };

// Everything a run's next steps depend on beyond its scene (checkpoint and restart): the
// particles in their present order, the clock and the counters, the positions the neighbour lists
// were last built at (the lists are rebuilt from them, the same lists), the viscous operator of the
// last step and the implicit viscosity's starting guess. A simulation of the same scene restored
// from it continues bit for bit as the one it was taken from.
struct SimulationState {
  Particles particles;
  double time = 0.0, time_error = 0.0, rates_time = 0.0, max_acceleration = 0.0, membrane_stiffness = 0.0;
  double advection_interval = 0.0, advection_elapsed = 0.0;  // the advection step, and how far into it
  std::uint64_t steps = 0, pair_interactions = 0, neighbour_builds = 0, advection_steps = 0;
  std::vector<double> built_x, built_y;
  ViscousOperator viscous_operator;  // implicit viscosity only
  ImplicitViscosity::State implicit_viscosity;
};

class Simulation {
 public:
  // Takes the particles of a scene and, for a scene with cells, their membranes, membranes[c] that
  // of cell c (its ring positions in Particles::ring of the particles of Particles::cell c);
  // computes the initial density, pressure and accelerations. Throws std::invalid_argument for
  // inconsistent physics (a forced time step above the bound, a periodic length below twice the
  // support, a non-positive h, c or rho0, a ring that does not match its membrane, membranes
  // with different repulsions).
  Simulation(Particles particles, const Physics& physics, const Domain& domain, std::vector<Membrane> membranes);
  // A scene with one cell (or none: an empty membrane).
  Simulation(Particles particles, const Physics& physics, const Domain& domain, Membrane membrane = {});

  // Steps until time() == t_end exactly (the last step is shortened). Calls after_step after every
  // step. Throws InstabilityError when a stability check fails.
  void advance_to(double t_end, const std::function<void(const Simulation&)>& after_step = {});

  // The state to continue from (SimulationState), and continuing from one taken from a
  // simulation of the same scene: throws std::invalid_argument if its particles are not the scene's
  // (their number, ids or kinds differ).
  SimulationState state() const;
  void restore(const SimulationState& state);

  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  // Advection steps completed: with dual time stepping the steps that evaluated the viscous
  // force (steps() counts the acoustic sub-steps); with single time stepping those that
  // evaluated the kernel correction and the shifting.
  std::uint64_t advection_steps() const { return advection_steps_; }
  // Ordered pairs (i, j) within the support evaluated by the momentum pass, summed over steps.
  std::uint64_t pair_interactions() const { return pair_interactions_; }
  // Implicit viscosity: the conjugate-gradient solves (one per velocity component and half step)
  // and their iterations so far; 0 with explicit viscosity.
  std::uint64_t viscous_solves() const { return implicit_viscosity_ ? implicit_viscosity_->solves() : 0; }
  std::uint64_t viscous_iterations() const { return implicit_viscosity_ ? implicit_viscosity_->iterations() : 0; }
  const Particles& particles() const { return particles_; }
  const Physics& physics() const { return physics_; }
  const Domain& domain() const { return domain_; }
  bool has_cell() const { return !membranes_.empty(); }
  std::size_t cells() const { return membranes_.size(); }
  // Whether the particles that are not walls have more than one rest density or viscosity (or a
  // cell): what selects the multiphase momentum equation.
  bool multiphase() const { return multiphase_; }
  // Cell `cell`'s membrane; its contour, unwrapped from ring position 0 (empty without a cell);
  // and the particle index of each of its ring positions.
  const Membrane& membrane(std::size_t cell = 0) const { return membranes_.at(cell); }
  Contour membrane_contour(std::size_t cell = 0) const;
  const std::vector<std::uint32_t>& membrane_ring(std::size_t cell = 0) const { return rings_.at(cell); }
  // The bounds at the current state, and the step the next step takes (before shortening).
  TimeStepBounds time_step_bounds_now() const;
  double next_time_step() const;

  // For benchmarks (tests/benchmarks): the passes of a step on the present state, as a step runs
  // them. A neighbour search (binning and list build, due or not; no reorder); the density passes
  // (density, equation of state, the Adami wall states; a continuity density is not advanced); the
  // force passes (strain rates, the pair loop, the membrane laws).
  void run_neighbour_search();
  void run_density_passes();
  void run_force_passes();

 private:
  template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
  void step(double dt);
  template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
  void compute_rates(double dt);

  template <class Kernel, WallModel wall, bool multiphase> void acoustic_rates(double dt);
  template <class Kernel, WallModel wall> void density_passes(double dt, DensityForm form);
  template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase> void force_passes();
  template <class Kernel> void density_pass(double dt, DensityForm form);
  template <class Kernel> void regularity_pass();
  template <class Kernel> void adami_wall_states();
  template <class Kernel, WallModel wall> void strain_rate_pass();
  template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase> void momentum_pass();
  void membrane_pass();
  void implicit_kick(double tau);

  void kick(double half_dt);
  bool kick_and_drift(double half_dt, double dt);
  bool advection_step_ends(double dt) const;
  double advection_interval_now() const;
  void end_advection_step();
  void update_neighbours(bool due);
  void check_stability() const;
  void scan_stability(std::size_t i, std::size_t& first_nonfinite, std::size_t& first_outside, std::size_t& first_fast,
                      std::size_t& first_dense) const;
  void check_membrane() const;
  void find_rings();  // rings_ from the particles' ring positions and cells

  using StepFunction = void (Simulation::*)(double);
  using RatesFunction = void (Simulation::*)(double);
  void choose_step_functions();

  Particles particles_;
  Physics physics_;
  Domain domain_;
  NeighbourList neighbours_;
  RowOrder row_order_;  // the memory order of the particles, restored every few neighbour searches
  Particles::Scratch scratch_;
  std::vector<Membrane> membranes_;  // of each cell
  std::unique_ptr<ImplicitViscosity> implicit_viscosity_;  // null with explicit viscosity
  ViscousOperator viscous_operator_;
  std::vector<std::vector<std::uint32_t>> rings_;  // of each cell: particle index of each ring position
  std::vector<std::int32_t> ring_sizes_;           // of each cell
  double membrane_stiffness_ = 0.0, membrane_mass_ = 0.0;
  double max_sound_speed_ = 0.0;  // of the lightest phase
  bool multiphase_ = false;
  StepFunction step_function_ = nullptr;
  RatesFunction rates_function_ = nullptr;
  void (Simulation::*density_passes_function_)(double, DensityForm) = nullptr;
  void (Simulation::*force_passes_function_)() = nullptr;

  double time_ = 0.0;
  double time_error_ = 0.0;     // Kahan's compensation of the clock (advance_to)
  double step_end_time_ = 0.0;  // the clock at the end of the step being taken
  double rates_time_ = 0.0;  // the time the accelerations are computed for (body force F(t))
  std::uint64_t steps_ = 0;
  std::uint64_t pair_interactions_ = 0;
  double max_acceleration_ = 0.0;
  double max_kinematic_viscosity_ = 0.0;
  // Advection steps (dual time stepping, kernel correction, shifting): their length, the time
  // since the last one ended, how many have ended, whether the step being taken ends one, and the
  // largest speed of the last drift.
  bool dual_ = false;
  double advection_interval_ = 0.0, advection_elapsed_ = 0.0;
  std::uint64_t advection_steps_ = 0;
  bool ends_advection_step_ = true;
  bool last_step_ = false;
  double max_speed_ = 0.0;
  // The run-time checks' scan of the step's end state, when its last kick took it (check_stability):
  // the first fluid particle failing each check, or the particle count.
  struct StabilityScan {
    std::size_t first_nonfinite = 0, first_outside = 0, first_fast = 0, first_dense = 0;
  };
  StabilityScan stability_scan_;
  bool stability_scanned_ = false;
  // The thread split of each loop over the particles in a step (work_partition.h), one per loop:
  // their costs per particle differ (some skip the walls, some only visit them).
  struct LoopPartitions {
    explicit LoopPartitions(bool measured)
        : density(measured), regularity(measured), wall_states(measured), strain_rate(measured),
          momentum(measured), kick(measured), kick_and_drift(measured) {}
    WorkPartition density, regularity, wall_states, strain_rate, momentum, kick, kick_and_drift;
  };
  LoopPartitions partitions_;
};

}  // namespace sph
