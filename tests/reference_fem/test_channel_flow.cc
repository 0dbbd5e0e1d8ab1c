// The deal.II channel reference: Q2/Q1 holds Poiseuille and Couette flow exactly (the exact
// solutions are in the FE space, so this checks the set-up: periodicity, walls, body force);
// Newton for Navier-Stokes agrees with Stokes where inertia vanishes; direct and Krylov solvers
// agree; in the contraction, the flow rate is the same at every x up to the discretisation and
// converges; probes outside the mesh are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "reference_fem/channel_flow.h"
#include "reference_fem/startup_flow.h"

namespace {

using namespace reference_fem;

// The parachute channel of docs/physics.md section 3: W = 10 um, period 40 um.
ChannelShape straight_channel(double width = 10e-6, double period = 40e-6) {
  return {period, 0.0, {0.0, period}, {width, width}};
}

// The contraction of docs/physics.md section 3: period 50 um, 15 um ends, 5 um throat, linear tapers.
ChannelShape contraction() {
  const double um = 1e-6;
  return {50 * um, 0.0, {0, 5 * um, 15 * um, 35 * um, 45 * um, 50 * um},
          {15 * um, 15 * um, 5 * um, 5 * um, 15 * um, 15 * um}};
}

ChannelFlowParameters poiseuille(LinearSolver solver, FlowEquations equations) {
  ChannelFlowParameters p;
  p.channel = straight_channel();
  p.body_force = 80.0;  // U_max = F W^2 / (8 nu) = 1e-3 m/s
  p.cells_across = 3, p.refinements = 1;
  p.solver = solver, p.equations = equations;
  return p;
}

TEST(ChannelFlow, TaylorHoodHoldsPoiseuilleFlowExactly) {
  for (LinearSolver solver : {LinearSolver::direct, LinearSolver::krylov}) {
    const ChannelFlowParameters p = poiseuille(solver, FlowEquations::navier_stokes);
    ChannelFlow flow(p);
    flow.run();
    const double W = 10e-6, u_max = p.body_force * W * W / (8.0 * p.kinematic_viscosity);
    const auto error = flow.velocity_error([&](double, double y) {
      return std::array<double, 2>{{p.body_force / (2.0 * p.kinematic_viscosity) * (0.25 * W * W - y * y), 0.0}};
    });
    EXPECT_LT(error.max / u_max, 1e-10) << flow.statistics().linear_solver;
    // Q = 2/3 U_max W at every x, and as the mean over the period.
    for (double q : flow.flow_rates({0.0, 13e-6, 40e-6})) EXPECT_NEAR(q, 2.0 / 3.0 * u_max * W, 1e-10 * u_max * W);
    EXPECT_NEAR(flow.mean_flow_rate(), 2.0 / 3.0 * u_max * W, 1e-10 * u_max * W);
    // The pressure is periodic and flat (the body force drives the flow): zero mean, zero everywhere.
    for (const PointValue& v : flow.evaluate({{{5e-6, 0.0}}, {{20e-6, 3e-6}}}))
      EXPECT_LT(std::abs(v.p), 1e-9 * p.density * p.kinematic_viscosity * u_max / W);
  }
}

TEST(ChannelFlow, TaylorHoodHoldsCouetteFlowExactly) {
  ChannelFlowParameters p;
  p.channel = straight_channel(1e-3, 0.6e-3);  // the startup flows' plates, y from -l/2 to l/2
  p.upper_wall_velocity = 2.5e-5;
  p.cells_across = 2, p.refinements = 1;
  ChannelFlow flow(p);
  flow.run();
  const auto error = flow.velocity_error(
      [](double, double y) { return std::array<double, 2>{{2.5e-5 * (y + 0.5e-3) / 1e-3, 0.0}}; });
  EXPECT_LT(error.max / 2.5e-5, 1e-10);
  EXPECT_LT(error.rms / 2.5e-5, 1e-10);
}

TEST(ChannelFlow, StokesAndNavierStokesAgreeWhereInertiaVanishes) {
  // In the straight channel (u . grad) u = 0 exactly: Newton must stop after one step.
  ChannelFlow stokes(poiseuille(LinearSolver::direct, FlowEquations::stokes));
  ChannelFlow navier_stokes(poiseuille(LinearSolver::direct, FlowEquations::navier_stokes));
  stokes.run(), navier_stokes.run();
  EXPECT_EQ(navier_stokes.statistics().newton_iterations, 1);
  EXPECT_NEAR(stokes.mean_flow_rate(), navier_stokes.mean_flow_rate(), 1e-12 * stokes.mean_flow_rate());
}

TEST(ChannelFlow, ContractionFlowRateIsTheSameAtEveryXAndConverges) {
  // Averaged over the stretches between the knots, the flux is the one Taylor-Hood conserves
  // exactly (with periodicity right, nothing leaks at x = 0 = L); the pointwise section fluxes
  // differ from it at the discretisation error, which falls with refinement.
  const std::vector<double> knots = contraction().knot_x;
  const std::vector<double> stations = {0.0, 5e-6, 10e-6, 15e-6, 25e-6, 40e-6, 50e-6};
  double previous_spread = 0.0;
  for (int refinements : {0, 1, 2}) {
    ChannelFlowParameters p;
    p.channel = contraction();
    p.body_force = 1e2;
    p.cells_across = 4, p.refinements = refinements;
    ChannelFlow flow(p);
    flow.run();
    const double Q = flow.mean_flow_rate();
    ASSERT_GT(Q, 0.0);
    for (std::size_t k = 0; k + 1 < knots.size(); ++k)
      EXPECT_NEAR(flow.averaged_flow_rate(knots[k], knots[k + 1]), Q, 1e-10 * Q) << refinements << " " << k;
    double spread = 0.0;
    for (double q : flow.flow_rates(stations)) spread = std::max(spread, std::abs(q - Q) / Q);
    if (refinements > 0) {
      EXPECT_LT(spread, previous_spread / 3.0) << refinements;  // order > 1.58 in the mesh size
    }
    previous_spread = spread;
    EXPECT_LT(flow.statistics().final_residual, 1e-11);
  }
}

TEST(ChannelFlow, DirectAndKrylovSolversAgreeInTheContraction) {
  ChannelFlowParameters p;
  p.channel = contraction();
  p.body_force = 1e2;
  p.cells_across = 4, p.refinements = 1;
  p.solver = LinearSolver::direct;
  ChannelFlow direct(p);
  p.solver = LinearSolver::krylov;
  ChannelFlow krylov(p);
  direct.run(), krylov.run();
  EXPECT_GT(krylov.statistics().linear_iterations, 0);
  const std::vector<std::array<double, 2>> probes = {{{0.0, 0.0}}, {{25e-6, 0.0}}, {{10e-6, 2e-6}}, {{45e-6, -7e-6}}};
  const auto a = direct.evaluate(probes), b = krylov.evaluate(probes);
  const double u_throat = a[1].u;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    EXPECT_NEAR(a[i].u, b[i].u, 1e-9 * u_throat);
    EXPECT_NEAR(a[i].v, b[i].v, 1e-9 * u_throat);
  }
}

TEST(ChannelFlow, RefusesBadParametersAndPointsOutsideTheMesh) {
  ChannelFlowParameters p = poiseuille(LinearSolver::direct, FlowEquations::stokes);
  p.degree = 1;
  EXPECT_THROW(ChannelFlow{p}, std::invalid_argument);
  p = poiseuille(LinearSolver::direct, FlowEquations::stokes);
  p.channel.knot_width = {10e-6, -1.0};
  EXPECT_THROW(ChannelFlow{p}, std::invalid_argument);
  ChannelFlow flow(poiseuille(LinearSolver::direct, FlowEquations::stokes));
  flow.run();
  EXPECT_THROW(flow.evaluate({{{20e-6, 6e-6}}}), std::invalid_argument);  // above the upper wall
}

TEST(ChannelFlow, StartupPoiseuilleConvergesToTheSeriesAtSecondOrderInTime) {
  // The thesis' plates (l = 1 mm, nu = 1e-6, F = 2e-4: U_max = 2.5e-5 m/s), 32 Q2 cells across:
  // BDF2 against the series at two comparison times, for three time steps.
  const double l = 1e-3, F = 2e-4, u_max = 2.5e-5;
  const reference_fem::PoiseuilleSeries series({l, 1e-6}, F);
  ChannelFlowParameters p;
  p.channel = straight_channel(l, 0.25e-3);
  p.body_force = F;
  p.cells_across = 8, p.refinements = 2;
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i <= 20; ++i) points.push_back({{0.1e-3, -0.5 * l + l * i / 20.0}});
  std::vector<double> errors;
  for (int steps_per_interval : {2, 4, 8}) {
    ChannelFlow flow(p);
    double error = 0.0;
    flow.run_transient(0.0225 / steps_per_interval, {0.0225, 0.1125}, [&](double t) {
      for (const PointValue& v : flow.evaluate(points))
        error = std::max(error, std::abs(v.u - series.velocity(v.y + 0.5 * l, t)) / u_max);
    });
    EXPECT_EQ(flow.statistics().time_steps, 5 * steps_per_interval);
    errors.push_back(error);
  }
  // Measured: 6.2e-3, 1.7e-3, 4.1e-4 of U_max (orders 1.9 and 2.0).
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_GT(std::log2(errors[0] / errors[1]), 1.8) << errors[0] << " " << errors[1];
  EXPECT_GT(std::log2(errors[1] / errors[2]), 1.8) << errors[1] << " " << errors[2];
}

TEST(ChannelFlow, WritesOneVtuForAllRanks) {
  ChannelFlow flow(poiseuille(LinearSolver::direct, FlowEquations::stokes));
  flow.run();
  const std::string path = ::testing::TempDir() + "channel_flow_test.vtu";
  flow.write_vtu(path, 0.125);
  std::ifstream in(path);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  // The time under VTK's name and deal.II's (deal.II repeats its field data with each rank's piece).
  for (const std::string name : {"TimeValue", "TIME"}) {
    int found = 0;
    for (std::size_t at = text.find("Name=\"" + name + "\""); at != std::string::npos;
         at = text.find("Name=\"" + name + "\"", at + 1), ++found) {
      const std::size_t value = text.find('>', at) + 1;
      EXPECT_DOUBLE_EQ(std::stod(text.substr(value, text.find('<', value) - value)), 0.125) << name;
    }
    EXPECT_GE(found, 1) << name;
  }
}

}  // namespace

int main(int argc, char** argv) {
  reference_fem::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
