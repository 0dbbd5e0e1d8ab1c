#include "implicit_viscosity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sph {

ImplicitViscosity::ImplicitViscosity(double theta, double tolerance, int max_iterations, bool measured_split)
    : theta_(theta), tolerance_(tolerance), max_iterations_(max_iterations), splits_(measured_split) {
  if (!(theta >= 0.5 && theta <= 1.0)) throw std::invalid_argument("implicit viscosity: theta must be in [1/2, 1]");
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw std::invalid_argument("implicit_viscosity_tolerance must be in (0, 1)");
  if (max_iterations < 1) throw std::invalid_argument("implicit_viscosity_max_iterations must be >= 1");
}

// Room for row u of the matrix (the particle i = particle_[u]): the diagonal and one value per
// neighbour of i that is not a wall. Each kick fills a row with the diagonal and the neighbours
// within the support (the list's skin holds more), in ascending column (the lists are in
// ascending j, and the unknowns number the particles in order).
void ImplicitViscosity::build_pattern(const Particles& p, const NeighbourList& list) {
  const std::size_t n = p.size();
  unknown_.assign(n, -1);
  particle_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!is_wall(p.kind[i])) {
      unknown_[i] = static_cast<std::int32_t>(particle_.size());
      particle_.push_back(static_cast<std::uint32_t>(i));
    }
  const std::int32_t unknowns = static_cast<std::int32_t>(particle_.size());
  row_start_.assign(unknowns + 1, 0);
  for (std::int32_t u = 0; u < unknowns; ++u) {
    const std::size_t i = particle_[u];
    std::int32_t count = 1;
    for (std::uint32_t k = list.entries_begin(i); k < list.entries_end(i); ++k)
      if (unknown_[list.entry(k)] >= 0) ++count;
    row_start_[u + 1] = row_start_[u] + count;
  }
  row_end_.assign(row_start_.begin(), row_start_.end() - 1);
  column_.resize(row_start_[unknowns]);
  value_.resize(row_start_[unknowns]);
  inverse_diagonal_.resize(unknowns);
  for (int c = 0; c < 2; ++c) {
    rhs_[c].resize(unknowns);
    increment_[c].assign(unknowns, 0.0);  // the unknowns are renumbered: no guess carries over
    residual_[c].resize(unknowns);
    preconditioned_[c].resize(unknowns);
    direction_[c].resize(unknowns);
    direction_product_[c].resize(unknowns);
    product_[c].resize(unknowns);
  }
  pattern_builds_ = list.builds();
  pattern_particles_ = n;
}

ImplicitViscosity::State ImplicitViscosity::state(const NeighbourList& list) const {
  State s;
  s.warm = pattern_builds_ == list.builds() && !particle_.empty();
  if (s.warm) {
    s.increment_x = increment_[0];
    s.increment_y = increment_[1];
  }
  s.half_steps = half_steps_;
  s.solves = solves_;
  s.iterations = iterations_;
  return s;
}

void ImplicitViscosity::restore(const Particles& p, const NeighbourList& list, const State& state) {
  build_pattern(p, list);
  if (state.warm) {
    if (state.increment_x.size() != increment_[0].size() || state.increment_y.size() != increment_[1].size())
      throw std::invalid_argument("implicit viscosity: the checkpoint's " + std::to_string(state.increment_x.size()) +
                                  " unknowns do not fit the scene's " + std::to_string(increment_[0].size()));
    increment_[0] = state.increment_x;
    increment_[1] = state.increment_y;
  } else {
    pattern_builds_ = 0;  // the next kick builds the pattern anew, as the interrupted run's did
  }
  half_steps_ = state.half_steps;
  solves_ = state.solves;
  iterations_ = state.iterations;
}

// One thread team per kick: the system's rows, the conjugate gradients and the update, each
// loop over blocks of `block` rows split over the threads by their measured speeds
// (work_partition.h), with barriers only where a loop reads what another thread wrote.
bool ImplicitViscosity::kick(Particles& p, const NeighbourList& list, const ViscousOperator& op, double tau) {
  if (pattern_builds_ != list.builds() || pattern_particles_ != p.size()) build_pattern(p, list);
  const std::int32_t unknowns = static_cast<std::int32_t>(particle_.size());
  if (unknowns == 0 || tau <= 0.0) return true;
  // Rannacher's start (1984): the first half steps by backward Euler, which damps the grid-scale
  // modes of a sudden start (a body force switched on, a plate set moving) that Crank-Nicolson
  // would carry on as a slowly decaying zigzag.
  const double theta = half_steps_ < damped_start_half_steps ? 1.0 : theta_;
  ++half_steps_;
  const double implicit = tau * theta;
  const std::int32_t blocks = (unknowns + block - 1) / block;
  partial_sums_.resize(2 * static_cast<std::size_t>(most_sums) * blocks);
  Outcome outcome;
#pragma omp parallel
  {
    // A = M + tau theta K, rhs = tau (b - K v + M a), row by row.
    splits_.rows.for_each(blocks, [&](std::size_t k) {
      for (std::int32_t u = first_row(k); u < end_row(k, unknowns); ++u) {
        const std::size_t i = particle_[u];
        double diagonal = op.wall_diagonal[i];
        double kv_x = op.wall_diagonal[i] * p.vx[i], kv_y = op.wall_diagonal[i] * p.vy[i];
        // The row's entries: the neighbours that are unknowns and within the support (a zero
        // weight, beyond it, adds nothing to any sum), the diagonal in its place by column.
        std::int32_t s = row_start_[u], diagonal_slot = -1;
        for (std::uint32_t e = list.entries_begin(i); e < list.entries_end(i); ++e) {
          const std::uint32_t j = list.entry(e);
          const std::int32_t c = unknown_[j];
          const double w = op.weight[e];
          if (c < 0 || w == 0.0) continue;
          if (diagonal_slot < 0 && c > u) {
            diagonal_slot = s;
            column_[s++] = u;
          }
          column_[s] = c;
          value_[s++] = -implicit * w;
          diagonal += w;
          kv_x += w * (p.vx[i] - p.vx[j]);
          kv_y += w * (p.vy[i] - p.vy[j]);
        }
        if (diagonal_slot < 0) {
          diagonal_slot = s;
          column_[s++] = u;
        }
        row_end_[u] = s;
        value_[diagonal_slot] = p.m[i] + implicit * diagonal;
        inverse_diagonal_[u] = 1.0 / value_[diagonal_slot];
        rhs_[0][u] = tau * (op.wall_source_x[i] - kv_x + p.m[i] * p.ax[i]);
        rhs_[1][u] = tau * (op.wall_source_y[i] - kv_y + p.m[i] * p.ay[i]);
      }
    });
#pragma omp barrier
    const Outcome mine = conjugate_gradients(blocks);
    if (mine.converged)
      splits_.update.for_each(blocks, [&](std::size_t k) {
        for (std::int32_t u = first_row(k); u < end_row(k, unknowns); ++u) {
          const std::size_t i = particle_[u];
          p.vx[i] += increment_[0][u];
          p.vy[i] += increment_[1][u];
        }
      });
    if (omp_get_thread_num() == 0) outcome = mine;
  }
  ++solves_;
  iterations_ += static_cast<std::uint64_t>(outcome.iterations);
  last_error_ = outcome.error;
  return outcome.converged;
}

// Preconditioned conjugate gradients with the Jacobi preconditioner M^-1 = diag(A)^-1, in
// Chronopoulos & Gear's form (1989; Ghysels & Vanroose 2014, algorithm 2), for the two components
// side by side: the two dot products of an iteration, (r, u) and (A u, u), are taken in one sweep,
// after the matrix product, so that an iteration has two barriers (after the vector updates, after
// the product) where Hestenes & Stiefel's has three:
//
//   r_0 = b - A x_0, u_0 = M^-1 r_0, w_0 = A u_0, gamma_0 = (r_0, u_0), alpha_0 = gamma_0 / (w_0, u_0)
//   p_i = u_i + beta_i p_{i-1},  s_i = w_i + beta_i s_{i-1}          (s_i = A p_i; beta_0 = 0)
//   x_{i+1} = x_i + alpha_i p_i,  r_{i+1} = r_i - alpha_i s_i,  u_{i+1} = M^-1 r_{i+1}
//   w_{i+1} = A u_{i+1},  gamma_{i+1} = (r_{i+1}, u_{i+1}),  delta = (w_{i+1}, u_{i+1})
//   beta_{i+1} = gamma_{i+1} / gamma_i,  alpha_{i+1} = gamma_{i+1} / (delta - beta_{i+1} gamma_{i+1} / alpha_i)
//
// A component stops updating once |r| <= tolerance |rhs|. The last increment is the first guess:
// consecutive kicks change the velocities alike. Called by every thread of the kick's team; every
// thread returns the same.
//
// Dot products: each block of rows sums its own part (in row order), then every thread sums the
// blocks in block order itself, so the result does not depend on how the blocks are shared out
// and every thread holds the same sums without waiting for one to write them. The vector updates
// and the products write their blocks' sums to two buffers in turn: a buffer is written again
// only after a barrier that every thread passes after reading it. Blocks of 64 rows: the thesis's
// parachute at 0.5 um has 1585 unknowns, 25 blocks.
ImplicitViscosity::Outcome ImplicitViscosity::conjugate_gradients(std::int32_t blocks) {
  const std::int32_t n = static_cast<std::int32_t>(particle_.size());
  const std::int32_t* row = row_start_.data();
  const std::int32_t* row_end = row_end_.data();
  const std::int32_t* col = column_.data();
  const double* a = value_.data();
  const double* d = inverse_diagonal_.data();
  double* x[2] = {increment_[0].data(), increment_[1].data()};
  double* r[2] = {residual_[0].data(), residual_[1].data()};
  double* u[2] = {preconditioned_[0].data(), preconditioned_[1].data()};
  double* pd[2] = {direction_[0].data(), direction_[1].data()};
  double* s[2] = {direction_product_[0].data(), direction_product_[1].data()};
  double* w[2] = {product_[0].data(), product_[1].data()};
  const double* b[2] = {rhs_[0].data(), rhs_[1].data()};
  double* const vector_sums = partial_sums_.data();
  double* const product_sums = partial_sums_.data() + most_sums * blocks;
  auto add_blocks = [&](const double* partial, int count, double* sums) {
    for (int j = 0; j < count; ++j) sums[j] = 0.0;
    for (std::int32_t k = 0; k < blocks; ++k)
      for (int j = 0; j < count; ++j) sums[j] += partial[most_sums * k + j];
  };
  // Row v of A times the two components of y.
  auto row_times = [&](std::int32_t v, double* const y[2], double& ay0, double& ay1) {
    ay0 = 0.0, ay1 = 0.0;
    for (std::int32_t e = row[v]; e < row_end[v]; ++e) {
      ay0 += a[e] * y[0][col[e]];
      ay1 += a[e] * y[1][col[e]];
    }
  };
  // w = A u on the block's rows, and its sums (r, u), (w, u) per component.
  auto product = [&](std::size_t k) {
    double sums[4] = {0, 0, 0, 0};
    for (std::int32_t v = first_row(k); v < end_row(k, n); ++v) {
      double au0, au1;
      row_times(v, u, au0, au1);
      w[0][v] = au0;
      w[1][v] = au1;
      sums[0] += r[0][v] * u[0][v];
      sums[1] += r[1][v] * u[1][v];
      sums[2] += au0 * u[0][v];
      sums[3] += au1 * u[1][v];
    }
    for (int j = 0; j < 4; ++j) product_sums[most_sums * k + j] = sums[j];
  };

  const double tol2 = tolerance_ * tolerance_;
  double bb[2], rr[2], gamma[2], alpha[2] = {0, 0}, beta[2] = {0, 0};
  // r = b - A x, u = M^-1 r; (b, b), (r, r).
  splits_.residual.for_each(blocks, [&](std::size_t k) {
    double sums[4] = {0, 0, 0, 0};
    for (std::int32_t v = first_row(k); v < end_row(k, n); ++v) {
      double ax0, ax1;
      row_times(v, x, ax0, ax1);
      r[0][v] = b[0][v] - ax0;
      r[1][v] = b[1][v] - ax1;
      u[0][v] = d[v] * r[0][v];
      u[1][v] = d[v] * r[1][v];
      sums[0] += b[0][v] * b[0][v];
      sums[1] += b[1][v] * b[1][v];
      sums[2] += r[0][v] * r[0][v];
      sums[3] += r[1][v] * r[1][v];
    }
    for (int j = 0; j < 4; ++j) vector_sums[most_sums * k + j] = sums[j];
  });
#pragma omp barrier
  {
    double sums[4];
    add_blocks(vector_sums, 4, sums);
    bb[0] = sums[0], bb[1] = sums[1], rr[0] = sums[2], rr[1] = sums[3];
  }
  // A zero right-hand side has the solution 0, whatever the guess.
  if (bb[0] == 0.0 || bb[1] == 0.0) {
    const bool zero0 = bb[0] == 0.0, zero1 = bb[1] == 0.0;
#pragma omp for schedule(static)
    for (std::int32_t v = 0; v < n; ++v) {
      if (zero0) x[0][v] = r[0][v] = u[0][v] = 0.0;
      if (zero1) x[1][v] = r[1][v] = u[1][v] = 0.0;
    }
    if (zero0) rr[0] = 0.0;
    if (zero1) rr[1] = 0.0;
  }
  bool done[2] = {rr[0] <= tol2 * bb[0], rr[1] <= tol2 * bb[1]};
  int iterations = 0;
  while (!(done[0] && done[1])) {
    // Every thread holds the same sums here and takes the same decisions.
    // w = A u; gamma = (r, u), and alpha_0 = gamma_0 / (w_0, u_0) or the recurrence's beta, alpha.
    splits_.product.for_each(blocks, product);
#pragma omp barrier
    double sums[4];
    add_blocks(product_sums, 4, sums);
    for (int c = 0; c < 2; ++c) {
      if (done[c]) continue;  // a finished component keeps its x: alpha 0 from now on
      if (iterations == 0) {
        gamma[c] = sums[c];
        alpha[c] = gamma[c] / sums[2 + c];
      } else {
        beta[c] = sums[c] / gamma[c];
        gamma[c] = sums[c];
        alpha[c] = gamma[c] / (sums[2 + c] - beta[c] * gamma[c] / alpha[c]);
      }
    }
    // p = u + beta p, s = w + beta s (p = u, s = w at first), x += alpha p, r -= alpha s,
    // u = M^-1 r; (r, r).
    const bool first = iterations == 0;
    splits_.vectors.for_each(blocks, [&](std::size_t k) {
      double sums[2] = {0, 0};
      for (std::int32_t v = first_row(k); v < end_row(k, n); ++v)
        for (int c = 0; c < 2; ++c) {
          if (!done[c]) {
            pd[c][v] = first ? u[c][v] : u[c][v] + beta[c] * pd[c][v];
            s[c][v] = first ? w[c][v] : w[c][v] + beta[c] * s[c][v];
            x[c][v] += alpha[c] * pd[c][v];
            r[c][v] -= alpha[c] * s[c][v];
            u[c][v] = d[v] * r[c][v];
          }
          sums[c] += r[c][v] * r[c][v];
        }
      vector_sums[most_sums * k] = sums[0];
      vector_sums[most_sums * k + 1] = sums[1];
    });
#pragma omp barrier
    add_blocks(vector_sums, 2, rr);
    ++iterations;
    for (int c = 0; c < 2; ++c) done[c] = done[c] || rr[c] <= tol2 * bb[c];
    if (iterations >= max_iterations_) break;
  }
  Outcome outcome;
  outcome.converged = rr[0] <= tol2 * bb[0] && rr[1] <= tol2 * bb[1];
  outcome.iterations = iterations;
  // NaN when a sum is not finite (std::max would drop a NaN second argument).
  const double error0 = bb[0] == 0.0 ? 0.0 : std::sqrt(rr[0] / bb[0]);
  const double error1 = bb[1] == 0.0 ? 0.0 : std::sqrt(rr[1] / bb[1]);
  outcome.error = std::isnan(error0) || std::isnan(error1) ? std::numeric_limits<double>::quiet_NaN()
                                                           : std::max(error0, error1);
  return outcome;
}

}  // namespace sph
