// Implicit viscosity: the viscous term of the momentum equation as a linear operator on the
// velocities of every particle that is not a wall (docs/physics.md section 1; Morris 1997 eq. 30 and,
// with several phases, Hu & Adams 2006 eq. 8),
//
//   m_i dv_i/dt = sum_j w_ij (v_j - v_i) - d_i v_i + b_i  =  (b - K v)_i,
//
// w_ij = w_ji >= 0 the pair weights (m_i times minus the Morris pair coefficient), d_i and b_i
// what the wall neighbours add (their velocity is known: the wall's own, or the wall model's
// extrapolation of it). K is symmetric positive semi-definite. A kick of the kick-drift-kick step
// over tau then takes the viscous term by the theta scheme and the other accelerations a (pressure,
// body force, membrane) as they are,
//
//   (M + tau theta K) dv = tau (b - K v + M a),   v <- v + dv,
//
// which keeps the steady state of the explicit step exactly (dv = 0 where b - K v + M a = 0) and,
// the body force being inside the solve, has no splitting error in the wall layers. This
// is a symmetric positive definite system for the increment dv, solved by conjugate gradients with
// the Jacobi preconditioner (in Chronopoulos & Gear's form: one sweep for an iteration's dot
// products), both velocity components in the same sweeps over the matrix and one thread team per
// kick (with a few thousand unknowns a solve is dozens of microseconds, and a
// general solver's per-operation threading and temporaries would cost more than the arithmetic;
// the tests check this solver against Eigen's sparse LDLT factorisation of the same matrix). The
// sparsity pattern is the Verlet neighbour list's (entries in the skin carry weight 0), rebuilt
// only after a neighbour search; the weights are written at every step by the momentum pass
// (Simulation), which knows the kernel and the walls.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbour_list.h"
#include "particles.h"
#include "work_partition.h"

namespace sph {

// The operator K, b at one configuration: a weight per neighbour-list entry of each particle that
// is not a wall (0 for its wall neighbours; the walls' own entries are not read), and per particle the wall
// terms d_i (kg/(m s)) and b_i (its x and y components, kg m/(m s^2)).
struct ViscousOperator {
  std::vector<double> weight;
  std::vector<double> wall_diagonal, wall_source_x, wall_source_y;
  void resize(std::size_t particles, std::size_t entries) {
    weight.resize(entries);
    wall_diagonal.resize(particles);
    wall_source_x.resize(particles);
    wall_source_y.resize(particles);
  }
};

class ImplicitViscosity {
 public:
  // theta: 1/2 Crank-Nicolson, 1 backward Euler. The conjugate gradients stop at |residual| <=
  // tolerance |right-hand side|; more than max_iterations is a failure (advance() returns false).
  // measured_split: the loops over the rows split over the threads by their measured speeds
  // (work_partition.h), or equally.
  ImplicitViscosity(double theta, double tolerance, int max_iterations, bool measured_split = true);

  // One kick over tau of the velocities of every particle but the walls, with the operator `op` on
  // the pattern of `list` (whose lists were built at the particles' present order) and the
  // accelerations p.ax, p.ay. Returns false if the conjugate gradients did not converge (the
  // velocities are then unchanged).
  bool kick(Particles& p, const NeighbourList& list, const ViscousOperator& op, double tau);

  // What the next kick depends on besides the particles and the list (checkpoint and restart):
  // the conjugate gradients' starting guess, valid while the pattern is the list's, and the counts.
  struct State {
    bool warm = false;  // the increments are on the present list's pattern
    std::vector<double> increment_x, increment_y;
    std::uint64_t half_steps = 0, solves = 0, iterations = 0;
  };
  State state(const NeighbourList& list) const;
  // Builds the pattern on `list` (restored to the lists of the state's run) and takes the state.
  // Throws std::invalid_argument if the increments do not fit the pattern.
  void restore(const Particles& p, const NeighbourList& list, const State& state);

  std::uint64_t solves() const { return solves_; }          // one per kick (both components)
  std::uint64_t iterations() const { return iterations_; }  // summed over solves
  double last_error() const { return last_error_; }           // largest relative residual of the last solve

  // The last kick's system in compressed rows (for tests): A = M + tau theta K over the unknowns,
  // the right-hand sides, and the unknown of each particle (-1 for walls).
  // Row u's entries are row_start()[u] .. row_end()[u] - 1.
  const std::vector<std::int32_t>& row_start() const { return row_start_; }
  const std::vector<std::int32_t>& row_end() const { return row_end_; }
  const std::vector<std::int32_t>& column() const { return column_; }
  const std::vector<double>& value() const { return value_; }
  const std::vector<double>& right_hand_side(int component) const { return rhs_[component]; }
  const std::vector<std::int32_t>& unknown_of_particle() const { return unknown_; }

 private:
  void build_pattern(const Particles& p, const NeighbourList& list);
  // What a solve gives every thread of the team.
  struct Outcome {
    bool converged = false;
    int iterations = 0;
    double error = 0.0;  // the largest relative residual of the two components
  };
  // Conjugate gradients on A dv = rhs from the last increment, by every thread of a team; not
  // converged after max_iterations.
  Outcome conjugate_gradients(std::int32_t blocks);

  // The rows go to the threads, and their dot products are summed, in blocks of `block`.
  static constexpr std::int32_t block = 64;
  static constexpr int most_sums = 4;  // dot products per block in one sweep
  static std::int32_t first_row(std::size_t k) { return static_cast<std::int32_t>(k) * block; }
  static std::int32_t end_row(std::size_t k, std::int32_t rows) {
    return std::min(rows, (static_cast<std::int32_t>(k) + 1) * block);
  }

  double theta_, tolerance_;
  int max_iterations_;
  std::uint64_t pattern_builds_ = 0;   // the neighbour list's build count the pattern is from
  std::size_t pattern_particles_ = 0;
  std::vector<std::int32_t> unknown_;    // unknown of each particle, -1 for walls
  std::vector<std::uint32_t> particle_;  // particle of each unknown
  std::vector<std::int32_t> row_start_, row_end_, column_;  // the rows' room, the last kick's entries
  std::vector<double> value_, inverse_diagonal_;
  // Per component: right-hand side, increment (the solution), residual r, preconditioned residual
  // u, search direction p, A p (s), A u (w).
  std::vector<double> rhs_[2], increment_[2], residual_[2], preconditioned_[2], direction_[2],
      direction_product_[2], product_[2];
  // The thread split of each loop over the blocks (work_partition.h).
  struct Splits {
    explicit Splits(bool measured) : rows(measured), residual(measured), product(measured), vectors(measured),
                                     update(measured) {}
    WorkPartition rows, residual, product, vectors, update;
  };
  Splits splits_;
  // The conjugate gradients' dot products summed per block of rows, then over the blocks in
  // order: the same sums, bit for bit, whatever the thread count.
  std::vector<double> partial_sums_;
  static constexpr std::uint64_t damped_start_half_steps = 4;
  std::uint64_t half_steps_ = 0;
  std::uint64_t solves_ = 0, iterations_ = 0;
  double last_error_ = 0.0;
};

}  // namespace sph
