// The SUNDIALS-integrated startup flows against the series (within 1e-8 of U_ref at every
// comparison time: three orders below the SPH errors it judges), and the cases without a series against their exact
// long-time solution and against the exact steady flow of two layers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "reference_fem/startup_flow.h"
#include "reference_fem/startup_integration.h"
#include "reference_fem/startup_problem.h"

namespace {

using namespace reference_fem;

const double gap = 1e-3, density = 1e3, nu = 1e-6;  // the thesis's plates (docs/physics.md section 2)
const std::vector<double> comparison_times = {0.0225, 0.045, 0.1125, 0.225, 1.0};  // x l^2/nu = 1 s

std::vector<double> heights(int n) {
  std::vector<double> y(n + 1);
  for (int i = 0; i <= n; ++i) y[i] = gap * i / n;
  return y;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

TEST(IntegratedStartupFlow, MatchesTheCouetteSeries) {
  const double v0 = 2.5e-5;
  const CouetteSeries series({gap, nu}, v0);
  const IntegratedStartupFlow integrated(StartupProblem::couette(gap, density, nu, v0));
  EXPECT_DOUBLE_EQ(integrated.reference_velocity(), v0);
  const auto y = heights(200);
  for (double t : comparison_times)
    EXPECT_LT(max_difference(integrated.velocity(y, t), series.velocity(y, t)) / v0, 1e-8) << "t = " << t;
}

TEST(IntegratedStartupFlow, MatchesThePoiseuilleSeries) {
  const double F = 2e-4, u_max = F * gap * gap / (8.0 * nu);
  const PoiseuilleSeries series({gap, nu}, F);
  const IntegratedStartupFlow integrated(StartupProblem::poiseuille(gap, density, nu, F));
  EXPECT_NEAR(integrated.reference_velocity(), u_max, 1e-15 * u_max);
  const auto y = heights(200);
  for (double t : comparison_times)
    EXPECT_LT(max_difference(integrated.velocity(y, t), series.velocity(y, t)) / u_max, 1e-8) << "t = " << t;
  // Going back in time integrates again from the start and gives the same answer.
  EXPECT_LT(max_difference(integrated.velocity(y, 0.045), series.velocity(y, 0.045)) / u_max, 1e-8);
}

TEST(IntegratedStartupFlow, PulsatileForceReachesTheTimePeriodicSolution) {
  StartupProblem problem = StartupProblem::poiseuille(gap, density, nu, 2e-4);
  problem.body_force.pulsation = 0.5, problem.body_force.angular_frequency = 2.0 * M_PI * 2.0;  // 2 Hz
  const IntegratedStartupFlow integrated(problem);
  const TimePeriodicSolution periodic(problem);
  const auto y = heights(100);
  // After 6 l^2/nu the transient is below exp(-6 pi^2) ~ 1e-26 of U_ref.
  for (double t : {6.0, 6.1, 6.2}) {
    std::vector<double> exact(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) exact[i] = periodic.velocity(y[i], t);
    EXPECT_LT(max_difference(integrated.velocity(y, t), exact) / problem.reference_velocity(), 1e-8) << t;
  }
  // The pulsation is there: the flow at 6.0 s and 6.125 s (a quarter period) differ.
  EXPECT_GT(std::abs(periodic.velocity(0.5 * gap, 6.0) - periodic.velocity(0.5 * gap, 6.125)), 1e-2 * 2.5e-5);
}

TEST(IntegratedStartupFlow, OscillatingPlateReachesStokesSecondProblem) {
  StartupProblem problem = StartupProblem::couette(gap, density, nu, 2.5e-5);
  problem.upper_wall_velocity.pulsation = 1.0, problem.upper_wall_velocity.angular_frequency = 20.0;
  const IntegratedStartupFlow integrated(problem);
  const TimePeriodicSolution periodic(problem);
  const auto y = heights(100);
  for (double t : {6.0, 6.05}) {
    std::vector<double> exact(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) exact[i] = periodic.velocity(y[i], t);
    EXPECT_LT(max_difference(integrated.velocity(y, t), exact) / 2.5e-5, 1e-8) << t;
  }
}

TEST(IntegratedStartupFlow, TwoLayersReachTheirPiecewiseParabola) {
  // A plasma layer (mu = 1.2e-3) under a layer five times as viscous, driven by a body force.
  StartupProblem problem;
  problem.layers = {{0.3e-3, 1025.0, 1.2e-3}, {0.7e-3, 1100.0, 6e-3}};
  problem.body_force.mean = 2e-4;
  const TimePeriodicSolution steady(problem);
  // Interface conditions of the exact steady flow: u and mu u' continuous at y = 0.3 mm.
  // (One-sided second-order differences are exact for the quadratic of each layer.)
  const double yi = 0.3e-3, h = 1e-5;
  auto u = [&](double y) { return steady.steady_velocity(y); };
  EXPECT_NEAR(u(yi - 1e-15), u(yi + 1e-15), 1e-12 * 2.5e-5);
  const double below = 1.2e-3 * (3.0 * u(yi) - 4.0 * u(yi - h) + u(yi - 2.0 * h)) / (2.0 * h);
  const double above = 6e-3 * (-3.0 * u(yi) + 4.0 * u(yi + h) - u(yi + 2.0 * h)) / (2.0 * h);
  EXPECT_NEAR(below, above, 1e-9 * std::abs(below));
  const IntegratedStartupFlow integrated(problem);
  const auto y = heights(100);
  std::vector<double> exact(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) exact[i] = steady.steady_velocity(y[i]);
  // The slowest mode decays on l^2 / (pi^2 nu_min): nu_min = 1.17e-6, so 40 s is 460 decay times.
  EXPECT_LT(max_difference(integrated.velocity(y, 40.0), exact) / problem.reference_velocity(), 1e-9);
}

TEST(IntegratedStartupFlow, RefusesBadSettings) {
  const StartupProblem problem = StartupProblem::couette(gap, density, nu, 1e-5);
  EXPECT_THROW(IntegratedStartupFlow(problem, {8, 0, 1e-10, 0.0}), std::invalid_argument);
  EXPECT_THROW(IntegratedStartupFlow(problem, {0, 8, 1e-10, 0.0}), std::invalid_argument);
  EXPECT_THROW(IntegratedStartupFlow(problem, {8, 8, -1e-10, 0.0}), std::invalid_argument);
  EXPECT_THROW(IntegratedStartupFlow(problem, {8, 8, 1e-10, -1.0}), std::invalid_argument);
  StartupProblem no_fluid = problem;
  no_fluid.layers[0].dynamic_viscosity = 0.0;
  EXPECT_THROW(IntegratedStartupFlow{no_fluid}, std::invalid_argument);
}

}  // namespace
