// Implicit viscosity: the conjugate gradients solve the system they assemble (checked against a
// direct factorisation by Eigen), the system is the symmetric positive definite M + tau theta K,
// a periodic box keeps its total momentum, and the solver refuses what it cannot do.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <cmath>
#include <random>

#include "periodic_box.h"
#include "sph/channel_fill.h"
#include "sph/implicit_viscosity.h"
#include "sph/neighbour_list.h"
#include "sph/simulation.h"

namespace {

// A channel of 12 x 16 fluid particles jittered by 5% of the spacing, random velocities and
// accelerations, 3 wall rows each side; the Verlet lists built as the solver sees them.
struct Channel {
  sph::ChannelParticles fill;
  sph::NeighbourList list;
  Channel() : fill(make_fill()), list(fill.domain, 3.0 * spacing(), 0.3 * spacing()) {
    list.bin(fill.particles.x, fill.particles.y);
    list.build(fill.particles.x, fill.particles.y);
  }
  static double spacing() { return 1e-6; }
  static sph::ChannelParticles make_fill() {
    auto fill = sph::fill_straight_channel({16e-6, 0.0, 12e-6, 0.0, 1e-4}, 12, 3, {1e3, 1e-3});
    std::mt19937 random(5);
    std::uniform_real_distribution<double> jitter(-0.05e-6, 0.05e-6), speed(-1e-4, 1e-4), a(-1.0, 1.0);
    sph::Particles& p = fill.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (sph::is_wall(p.kind[i])) continue;
      p.x[i] += jitter(random);
      p.y[i] += jitter(random);
      p.vx[i] = speed(random);
      p.vy[i] = speed(random);
      p.ax[i] = a(random);
      p.ay[i] = a(random);
    }
    return fill;
  }
};

// Weights symmetric in i and j (a smooth function of the distance, times both masses), and wall
// terms d_i, b_i from the wall neighbours, as the momentum pass makes them.
sph::ViscousOperator symmetric_operator(const Channel& c) {
  const sph::Particles& p = c.fill.particles;
  sph::ViscousOperator op;
  op.resize(p.size(), c.list.entries());
  const double radius = 3.0 * Channel::spacing();
  for (std::size_t i = 0; i < p.size(); ++i) {
    op.wall_diagonal[i] = op.wall_source_x[i] = op.wall_source_y[i] = 0.0;
    c.list.for_each_entry(i, p.x, p.y, [&](std::uint32_t k, std::uint32_t j, double, double, double r2) {
      const double q = std::sqrt(r2) / radius;
      const double w = q < 1.0 ? p.m[i] * p.m[j] * 1e16 * (1.0 - q) * (1.0 - q) : 0.0;
      op.weight[k] = sph::is_wall(p.kind[j]) ? 0.0 : w;
      if (sph::is_wall(p.kind[j])) {
        op.wall_diagonal[i] += w;
        op.wall_source_x[i] += w * p.vx[j];
        op.wall_source_y[i] += w * p.vy[j];
      }
    });
  }
  return op;
}

TEST(ImplicitViscosity, ConjugateGradientsSolveTheAssembledSystemAsADirectSolverDoes) {
  for (double theta : {0.5, 1.0}) {
    Channel c;
    const sph::ViscousOperator op = symmetric_operator(c);
    sph::Particles before = c.fill.particles;
    sph::ImplicitViscosity implicit(theta, 1e-13, 1000);
    // Four kicks: the first four are backward Euler whatever theta is (Rannacher's start).
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(implicit.kick(c.fill.particles, c.list, op, 2e-7));
    // Redo the fifth kick from the state before it and compare with a sparse Cholesky solve.
    before = c.fill.particles;
    ASSERT_TRUE(implicit.kick(c.fill.particles, c.list, op, 2e-7));
    const auto& row = implicit.row_start();
    const int n = static_cast<int>(row.size()) - 1;
    ASSERT_EQ(n, static_cast<int>(before.count(sph::Kind::fluid)));
    Eigen::SparseMatrix<double, Eigen::RowMajor> a(n, n);
    std::vector<Eigen::Triplet<double>> entries;
    for (int u = 0; u < n; ++u)
      for (int k = row[u]; k < implicit.row_end()[u]; ++k) entries.emplace_back(u, implicit.column()[k], implicit.value()[k]);
    a.setFromTriplets(entries.begin(), entries.end());
    // Symmetric, with a diagonal that dominates its row (M + tau theta K, K a weighted Laplacian).
    EXPECT_LT((Eigen::SparseMatrix<double>(a) - Eigen::SparseMatrix<double>(a.transpose())).norm(), 1e-14 * a.norm());
    for (int u = 0; u < n; ++u) {
      double off = 0.0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(a, u); it; ++it)
        if (it.col() != u) off += std::abs(it.value());
      EXPECT_GT(a.coeff(u, u), off);
    }
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(a);
    ASSERT_EQ(direct.info(), Eigen::Success);
    const auto& unknown = implicit.unknown_of_particle();
    double largest = 0.0, difference = 0.0;
    for (int component = 0; component < 2; ++component) {
      const auto& rhs = implicit.right_hand_side(component);
      const Eigen::VectorXd exact = direct.solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), n));
      for (std::size_t i = 0; i < before.size(); ++i) {
        if (unknown[i] < 0) continue;
        const double dv = component == 0 ? c.fill.particles.vx[i] - before.vx[i] : c.fill.particles.vy[i] - before.vy[i];
        largest = std::max(largest, std::abs(exact[unknown[i]]));
        difference = std::max(difference, std::abs(dv - exact[unknown[i]]));
      }
    }
    EXPECT_GT(largest, 0.0);
    EXPECT_LT(difference, 1e-9 * largest) << "theta " << theta;
    // The walls are not unknowns and keep their velocity.
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (sph::is_wall(before.kind[i])) {
        EXPECT_EQ(c.fill.particles.vx[i], before.vx[i]);
      }
    }
  }
}

TEST(ImplicitViscosity, RightHandSideIsTheExplicitRateOfChange) {
  // rhs = tau (b - K v + M a): with zero weights and walls it is tau m a.
  Channel c;
  sph::ViscousOperator op;
  op.resize(c.fill.particles.size(), c.list.entries());
  std::fill(op.weight.begin(), op.weight.end(), 0.0);
  std::fill(op.wall_diagonal.begin(), op.wall_diagonal.end(), 0.0);
  std::fill(op.wall_source_x.begin(), op.wall_source_x.end(), 0.0);
  std::fill(op.wall_source_y.begin(), op.wall_source_y.end(), 0.0);
  const sph::Particles before = c.fill.particles;
  sph::ImplicitViscosity implicit(0.5, 1e-12, 100);
  ASSERT_TRUE(implicit.kick(c.fill.particles, c.list, op, 1e-3));
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (sph::is_wall(before.kind[i])) continue;
    EXPECT_NEAR(c.fill.particles.vx[i] - before.vx[i], 1e-3 * before.ax[i], 1e-12 * std::abs(before.ax[i]) + 1e-18);
    EXPECT_NEAR(c.fill.particles.vy[i] - before.vy[i], 1e-3 * before.ay[i], 1e-12 * std::abs(before.ay[i]) + 1e-18);
  }
}

TEST(ImplicitViscosity, ReportsFailureWhenTheIterationsRunOut) {
  Channel c;
  const sph::ViscousOperator op = symmetric_operator(c);
  const sph::Particles before = c.fill.particles;
  sph::ImplicitViscosity implicit(1.0, 1e-14, 1);
  EXPECT_FALSE(implicit.kick(c.fill.particles, c.list, op, 1e-5));
  EXPECT_GT(implicit.last_error(), 1e-14);
  EXPECT_EQ(c.fill.particles.vx, before.vx);  // unchanged
}

using sph_test::Box;

// 20 x 20 particles 1 um apart, jittered by 3%, velocities up to 1 mm/s, water; quintic, h = dx.
Box periodic_box(sph::ViscousIntegration integration) {
  const double dx = 1e-6;
  Box b = sph_test::jittered_periodic_box(20, dx, 0.03, 1e-3, 3);
  b.physics.kernel = sph::KernelType::quintic_spline;
  b.physics.smoothing_length = dx;
  b.physics.sound_speed = 0.25;
  b.physics.equation_of_state = sph::EquationOfState::relative;
  b.physics.viscous_integration = integration;
  b.physics.implicit_viscosity_tolerance = 1e-13;
  return b;
}

TEST(ImplicitViscosity, PeriodicBoxKeepsItsMomentumAndLosesKineticEnergyAtEightTimesTheViscousBound) {
  for (auto integration : {sph::ViscousIntegration::crank_nicolson, sph::ViscousIntegration::backward_euler}) {
    Box b = periodic_box(integration);
    const sph_test::Momentum before = sph_test::total_momentum(b.particles);
    sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
    const auto bounds = simulation.time_step_bounds_now();
    EXPECT_TRUE(std::isinf(bounds.viscous));
    // The acoustic bound 0.25 h / c is 8x the explicit viscous bound 0.125 h^2 / nu here.
    EXPECT_NEAR(simulation.next_time_step(), 8.0 * 0.125 * 1e-12 / 1e-6, 1e-20);
    simulation.advance_to(200 * simulation.next_time_step() * (1.0 - 1e-9));
    EXPECT_GE(simulation.viscous_solves(), 400u);
    const sph_test::Momentum after = sph_test::total_momentum(simulation.particles());
    EXPECT_NEAR(after.x, before.x, 1e-10 * before.scale);
    EXPECT_NEAR(after.y, before.y, 1e-10 * before.scale);
    EXPECT_LT(after.kinetic_energy, 0.5 * before.kinetic_energy);  // 200 steps are 200 viscous times dx^2 / nu
  }
}

TEST(ImplicitViscosity, IsRefusedWithTheStrainRateFormAndTheMembraneFactorIsBounded) {
  Box b = periodic_box(sph::ViscousIntegration::crank_nicolson);
  b.physics.viscosity = sph::ViscosityForm::strain_rate;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
  b.physics.viscosity = sph::ViscosityForm::morris;
  b.physics.membrane_time_step_factor = 4.5;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
  b.physics.membrane_time_step_factor = 4.0;
  EXPECT_NO_THROW(sph::Simulation(b.particles, b.physics, b.domain));
  b.physics.viscous_integration = sph::ViscousIntegration::explicit_step;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
}

}  // namespace
