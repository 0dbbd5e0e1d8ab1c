#include "implicit_viscosity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sph {

ImplicitViscosity::ImplicitViscosity(double theta, double tolerance, int max_iterations)
    : theta_(theta), tolerance_(tolerance), max_iterations_(max_iterations) {
  if (!(theta >= 0.5 && theta <= 1.0)) throw std::invalid_argument("implicit viscosity: theta must be in [1/2, 1]");
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw std::invalid_argument("implicit_viscosity_tolerance must be in (0, 1)");
  if (max_iterations < 1) throw std::invalid_argument("implicit_viscosity_max_iterations must be >= 1");
}

// Row u of the matrix (the particle i = particle_[u]): the diagonal and one value per neighbour
// of i that is not a wall, in ascending column (the lists are in ascending j, and the unknowns
// number the particles in order).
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
  column_.resize(row_start_[unknowns]);
  value_.resize(row_start_[unknowns]);
  slot_.assign(list.entries(), -1);
  diagonal_slot_.resize(unknowns);
  for (std::int32_t u = 0; u < unknowns; ++u) {
    const std::size_t i = particle_[u];
    std::int32_t s = row_start_[u];
    bool diagonal_placed = false;
    for (std::uint32_t k = list.entries_begin(i); k < list.entries_end(i); ++k) {
      const std::int32_t c = unknown_[list.entry(k)];
      if (c < 0) continue;
      if (!diagonal_placed && c > u) {
        diagonal_slot_[u] = s;
        column_[s++] = u;
        diagonal_placed = true;
      }
      slot_[k] = s;
      column_[s++] = c;
    }
    if (!diagonal_placed) {
      diagonal_slot_[u] = s;
      column_[s++] = u;
    }
  }
  inverse_diagonal_.resize(unknowns);
  for (int c = 0; c < 2; ++c) {
    rhs_[c].resize(unknowns);
    increment_[c].assign(unknowns, 0.0);  // the unknowns are renumbered: no guess carries over
    residual_[c].resize(unknowns);
    preconditioned_[c].resize(unknowns);
    direction_[c].resize(unknowns);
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
  // A = M + tau theta K, rhs = tau (b - K v + M a), row by row.
#pragma omp parallel for schedule(static)
  for (std::int32_t u = 0; u < unknowns; ++u) {
    const std::size_t i = particle_[u];
    double diagonal = op.wall_diagonal[i];
    double kv_x = op.wall_diagonal[i] * p.vx[i], kv_y = op.wall_diagonal[i] * p.vy[i];
    for (std::uint32_t k = list.entries_begin(i); k < list.entries_end(i); ++k) {
      if (slot_[k] < 0) continue;
      const double w = op.weight[k];
      const std::uint32_t j = list.entry(k);
      value_[slot_[k]] = -implicit * w;
      diagonal += w;
      kv_x += w * (p.vx[i] - p.vx[j]);
      kv_y += w * (p.vy[i] - p.vy[j]);
    }
    value_[diagonal_slot_[u]] = p.m[i] + implicit * diagonal;
    inverse_diagonal_[u] = 1.0 / value_[diagonal_slot_[u]];
    rhs_[0][u] = tau * (op.wall_source_x[i] - kv_x + p.m[i] * p.ax[i]);
    rhs_[1][u] = tau * (op.wall_source_y[i] - kv_y + p.m[i] * p.ay[i]);
  }
  if (!solve()) return false;
#pragma omp parallel for schedule(static)
  for (std::int32_t u = 0; u < unknowns; ++u) {
    const std::size_t i = particle_[u];
    p.vx[i] += increment_[0][u];
    p.vy[i] += increment_[1][u];
  }
  return true;
}

// Preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad 2003, algorithm 9.1) with
// M^-1 = diag(A)^-1, for the two components side by side; a component stops updating once
// |r| <= tolerance |rhs|. The last increment is the first guess: consecutive kicks change the
// velocities alike.
bool ImplicitViscosity::solve() {
  const std::int32_t n = static_cast<std::int32_t>(particle_.size());
  const std::int32_t* row = row_start_.data();
  const std::int32_t* col = column_.data();
  const double* a = value_.data();
  const double* d = inverse_diagonal_.data();
  double* x[2] = {increment_[0].data(), increment_[1].data()};
  double* r[2] = {residual_[0].data(), residual_[1].data()};
  double* z[2] = {preconditioned_[0].data(), preconditioned_[1].data()};
  double* s[2] = {direction_[0].data(), direction_[1].data()};
  double* q[2] = {product_[0].data(), product_[1].data()};
  const double* b[2] = {rhs_[0].data(), rhs_[1].data()};

  // Dot products: each block of rows sums its own part (in row order), then every thread sums the
  // blocks in block order itself, so the result does not depend on how the blocks are shared out
  // and every thread holds the same sums without waiting for one to write them. The blocks' sums
  // alternate between two buffers: a buffer is written again only after a barrier that every
  // thread passes after reading it. Three barriers per iteration (the two products' loops, the
  // direction's update). Blocks of 64 rows share out evenly: the thesis's parachute at 0.5 um has
  // 1585 unknowns, 25 blocks of 64 (13 and 12 on two threads), where blocks of 256 made 7 (4 and 3).
  constexpr std::int32_t block = 64;
  const std::int32_t blocks = (n + block - 1) / block;
  constexpr int most_sums = 6;
  partial_sums_.resize(2 * static_cast<std::size_t>(most_sums) * blocks);
  double* const buffers[2] = {partial_sums_.data(), partial_sums_.data() + most_sums * blocks};
  auto add_blocks = [&](const double* partial, int count, double* sums) {
    for (int j = 0; j < count; ++j) sums[j] = 0.0;
    for (std::int32_t k = 0; k < blocks; ++k)
      for (int j = 0; j < count; ++j) sums[j] += partial[most_sums * k + j];
  };

  // What one thread returns (every thread has the same).
  double result_bb[2] = {0, 0}, result_rr[2] = {0, 0};
  int result_iterations = 0;
  const double tol2 = tolerance_ * tolerance_;
#pragma omp parallel
  {
    double bb[2], rr[2], rz[2], sq[2];
    int iterations = 0;
    // r = b - A x, z = D^-1 r, s = z; b . b, r . r, r . z.
    double* partial = buffers[0];
#pragma omp for schedule(static)
    for (std::int32_t k = 0; k < blocks; ++k) {
      double sums[6] = {0, 0, 0, 0, 0, 0};
      for (std::int32_t u = k * block; u < std::min(n, (k + 1) * block); ++u) {
        double ax0 = 0.0, ax1 = 0.0;
        for (std::int32_t e = row[u]; e < row[u + 1]; ++e) {
          ax0 += a[e] * x[0][col[e]];
          ax1 += a[e] * x[1][col[e]];
        }
        r[0][u] = b[0][u] - ax0;
        r[1][u] = b[1][u] - ax1;
        z[0][u] = d[u] * r[0][u];
        z[1][u] = d[u] * r[1][u];
        s[0][u] = z[0][u];
        s[1][u] = z[1][u];
        sums[0] += b[0][u] * b[0][u];
        sums[1] += b[1][u] * b[1][u];
        sums[2] += r[0][u] * r[0][u];
        sums[3] += r[1][u] * r[1][u];
        sums[4] += r[0][u] * z[0][u];
        sums[5] += r[1][u] * z[1][u];
      }
      for (int j = 0; j < 6; ++j) partial[most_sums * k + j] = sums[j];
    }
    {
      double sums[6];
      add_blocks(partial, 6, sums);
      bb[0] = sums[0], bb[1] = sums[1], rr[0] = sums[2], rr[1] = sums[3], rz[0] = sums[4], rz[1] = sums[5];
    }
    // A zero right-hand side has the solution 0, whatever the guess.
    if (bb[0] == 0.0 || bb[1] == 0.0) {
      const bool zero0 = bb[0] == 0.0, zero1 = bb[1] == 0.0;
#pragma omp for schedule(static)
      for (std::int32_t u = 0; u < n; ++u) {
        if (zero0) x[0][u] = r[0][u] = 0.0;
        if (zero1) x[1][u] = r[1][u] = 0.0;
      }
      if (zero0) rr[0] = 0.0;
      if (zero1) rr[1] = 0.0;
    }
    for (;;) {
      // Every thread holds the same sums here and takes the same decisions.
      const bool done0 = rr[0] <= tol2 * bb[0], done1 = rr[1] <= tol2 * bb[1];
      if ((done0 && done1) || iterations >= max_iterations_) break;
      // q = A s, and s . q
      partial = buffers[1];
#pragma omp for schedule(static)
      for (std::int32_t k = 0; k < blocks; ++k) {
        double sums[2] = {0, 0};
        for (std::int32_t u = k * block; u < std::min(n, (k + 1) * block); ++u) {
          double as0 = 0.0, as1 = 0.0;
          for (std::int32_t e = row[u]; e < row[u + 1]; ++e) {
            as0 += a[e] * s[0][col[e]];
            as1 += a[e] * s[1][col[e]];
          }
          q[0][u] = as0;
          q[1][u] = as1;
          sums[0] += s[0][u] * as0;
          sums[1] += s[1][u] * as1;
        }
        partial[most_sums * k] = sums[0];
        partial[most_sums * k + 1] = sums[1];
      }
      add_blocks(partial, 2, sq);
      const double alpha0 = done0 ? 0.0 : rz[0] / sq[0], alpha1 = done1 ? 0.0 : rz[1] / sq[1];
      const double rz0_old = rz[0], rz1_old = rz[1];
      // x += alpha s, r -= alpha q, z = D^-1 r; r . r, r . z.
      partial = buffers[0];
#pragma omp for schedule(static)
      for (std::int32_t k = 0; k < blocks; ++k) {
        double sums[4] = {0, 0, 0, 0};
        for (std::int32_t u = k * block; u < std::min(n, (k + 1) * block); ++u) {
          x[0][u] += alpha0 * s[0][u];
          x[1][u] += alpha1 * s[1][u];
          r[0][u] -= alpha0 * q[0][u];
          r[1][u] -= alpha1 * q[1][u];
          z[0][u] = d[u] * r[0][u];
          z[1][u] = d[u] * r[1][u];
          sums[0] += r[0][u] * r[0][u];
          sums[1] += r[1][u] * r[1][u];
          sums[2] += r[0][u] * z[0][u];
          sums[3] += r[1][u] * z[1][u];
        }
        for (int j = 0; j < 4; ++j) partial[most_sums * k + j] = sums[j];
      }
      {
        double sums[4];
        add_blocks(partial, 4, sums);
        rr[0] = sums[0], rr[1] = sums[1], rz[0] = sums[2], rz[1] = sums[3];
        ++iterations;
      }
      // s = z + beta s (a finished component keeps its s; its alpha is 0 from now on).
      const double beta0 = done0 ? 0.0 : rz[0] / rz0_old, beta1 = done1 ? 0.0 : rz[1] / rz1_old;
#pragma omp for schedule(static)
      for (std::int32_t u = 0; u < n; ++u) {
        s[0][u] = z[0][u] + beta0 * s[0][u];
        s[1][u] = z[1][u] + beta1 * s[1][u];
      }
    }
#pragma omp single nowait
    {
      result_bb[0] = bb[0], result_bb[1] = bb[1], result_rr[0] = rr[0], result_rr[1] = rr[1];
      result_iterations = iterations;
    }
  }
  const double* bb = result_bb;
  const double* rr = result_rr;
  const int iterations = result_iterations;
  const bool converged = rr[0] <= tol2 * bb[0] && rr[1] <= tol2 * bb[1];
  ++solves_;
  iterations_ += static_cast<std::uint64_t>(iterations);
  last_error_ = std::max(bb[0] > 0.0 ? std::sqrt(rr[0] / bb[0]) : 0.0, bb[1] > 0.0 ? std::sqrt(rr[1] / bb[1]) : 0.0);
  return converged;
}

}  // namespace sph
