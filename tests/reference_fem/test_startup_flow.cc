// The series solutions at known values: the steady states, the start from rest, an independent
// image (erfc) solution of startup Couette at short times, and the PDE u_t = nu u_yy + F itself.
#include <gtest/gtest.h>

#include <cmath>

#include "reference_fem/startup_flow.h"

namespace {

const reference_fem::PlateFlowParameters plates{1e-3, 1e-6};  // thesis: l = 1 mm, nu = 1e-6 m^2/s

TEST(PoiseuilleSeries, StartsFromRestAndReachesTheParabola) {
  const reference_fem::PoiseuilleSeries series(plates, 2e-4);
  EXPECT_DOUBLE_EQ(series.reference_velocity(), 2.5e-5);  // U_max = F l^2 / (8 nu)
  for (double y : {0.0, 1e-4, 5e-4, 9e-4}) {
    EXPECT_EQ(series.velocity(y, 0.0), 0.0);
    const double steady = 2e-4 / (2.0 * 1e-6) * y * (1e-3 - y);
    EXPECT_NEAR(series.velocity(y, 10.0), steady, 1e-14 * 2.5e-5);
  }
  // Just after the start the fluid far from the walls accelerates freely: u = F t.
  EXPECT_NEAR(series.velocity(5e-4, 1e-3), 2e-4 * 1e-3, 1e-13);
  // No-slip at the plates at every time.
  EXPECT_NEAR(series.velocity(0.0, 0.05), 0.0, 1e-14 * 2.5e-5);
  EXPECT_NEAR(series.velocity(1e-3, 0.05), 0.0, 1e-14 * 2.5e-5);
}

TEST(CouetteSeries, MatchesTheImageSolutionAtShortTimes) {
  // Method of images: u = v0 sum_k [erfc(((2k+1) l - y) / (2 sqrt(nu t))) - erfc(((2k+1) l + y) / (2 sqrt(nu t)))]
  const double v0 = 2.5e-5, l = plates.gap, nu = plates.kinematic_viscosity;
  const reference_fem::CouetteSeries series(plates, v0);
  for (double t : {1e-3, 0.0225, 0.1125}) {
    for (double y : {0.1e-3, 0.5e-3, 0.9e-3, 0.99e-3}) {
      double images = 0.0;
      for (int k = 0; k < 50; ++k)
        images += std::erfc(((2 * k + 1) * l - y) / (2.0 * std::sqrt(nu * t))) -
                  std::erfc(((2 * k + 1) * l + y) / (2.0 * std::sqrt(nu * t)));
      EXPECT_NEAR(series.velocity(y, t), v0 * images, 1e-13 * v0) << "t = " << t << ", y = " << y;
    }
  }
  EXPECT_GT(series.terms(1e-3), series.terms(0.0225));  // short times need more terms
}

TEST(CouetteSeries, ReachesTheLinearProfile) {
  const reference_fem::CouetteSeries series(plates, 2.5e-5);
  EXPECT_EQ(series.velocity(0.5e-3, 0.0), 0.0);
  EXPECT_NEAR(series.velocity(0.25e-3, 20.0), 2.5e-5 * 0.25, 1e-14 * 2.5e-5);
  EXPECT_NEAR(series.velocity(1e-3, 0.3), 2.5e-5, 1e-13 * 2.5e-5);
}

TEST(StartupSeries, SatisfyTheDiffusionEquation) {
  // Central differences of the series: u_t - nu u_yy - F = O(step^2) at interior points.
  const double F = 2e-4, nu = plates.kinematic_viscosity;
  const reference_fem::PoiseuilleSeries poiseuille(plates, F);
  const reference_fem::CouetteSeries couette(plates, 2.5e-5);
  const double dt = 1e-5, dy = 2e-6;
  for (double t : {0.05, 0.2}) {
    for (double y : {0.2e-3, 0.6e-3}) {
      auto residual = [&](const reference_fem::StartupFlow& flow, double force) {
        auto u = [&](double yy, double tt) { return flow.velocity(std::vector<double>{yy}, tt)[0]; };
        const double u_t = (u(y, t + dt) - u(y, t - dt)) / (2 * dt);
        const double u_yy = (u(y + dy, t) - 2 * u(y, t) + u(y - dy, t)) / (dy * dy);
        return u_t - nu * u_yy - force;
      };
      EXPECT_NEAR(residual(poiseuille, F), 0.0, 1e-3 * F);
      EXPECT_NEAR(residual(couette, 0.0), 0.0, 1e-3 * F);
    }
  }
}

TEST(StartupSeries, RefuseNonPositiveGapOrViscosity) {
  EXPECT_THROW(reference_fem::PoiseuilleSeries({0.0, 1e-6}, 2e-4), std::invalid_argument);
  EXPECT_THROW(reference_fem::CouetteSeries({1e-3, -1e-6}, 1.0), std::invalid_argument);
}

}  // namespace
