// Velocity profiles across a channel (coupling/velocity_profile): the Gauss-Legendre points span
// the section between its walls and integrate the parabola's flow rate exactly; profiles read
// from particles by MLS converge to the field the particles carry at second order.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "coupling/velocity_profile.h"
#include "sph/channel_fill.h"

namespace {

// The plane Poiseuille profile u = U (1 - (2 (y - c) / W)^2) of a straight channel.
double parabola(double y, double centre, double width, double U) {
  const double s = 2.0 * (y - centre) / width;
  return U * (1.0 - s * s);
}

TEST(VelocityProfile, SectionPointsSpanTheWallsAndIntegrateTheParabolaExactly) {
  const auto channel = coupling::ChannelGeometry::contraction({});
  for (double x : {0.0, 10e-6, 25e-6}) {
    const coupling::VelocityProfile points = coupling::section_points(channel, x, 8);
    ASSERT_EQ(points.y.size(), 8u);
    double sum = 0.0;
    for (std::size_t k = 0; k < 8; ++k) {
      EXPECT_GT(points.y[k], channel.lower_wall(x));
      EXPECT_LT(points.y[k], channel.upper_wall(x));
      sum += points.weight[k];
    }
    EXPECT_NEAR(sum, channel.width(x), 1e-15 * channel.width(x));
    const double W = channel.width(x);
    const auto profile = coupling::evaluate_profile(
        points, [&](double, double y) { return std::array<double, 2>{{parabola(y, channel.centre_y, W, 1e-3), 0.0}}; });
    EXPECT_NEAR(profile.flow_rate(), 2.0 / 3.0 * 1e-3 * W, 1e-14 * 1e-3 * W);
  }
  EXPECT_THROW(coupling::section_points(channel, 0.0, 0), std::invalid_argument);
}

// Particles of a straight channel carrying the parabola, read back at the section's points.
double interpolated_profile_error(int across, double* flow_rate_error) {
  const double W = 10e-6, U = 1e-3;
  const auto channel = coupling::ChannelGeometry::straight(W, 20e-6);
  sph::ChannelParticles fill = sph::fill_straight_channel(channel.straight_channel(0.0, 0.0), across, 3, {1e3, 1e-3});
  sph::Particles& p = fill.particles;
  for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = sph::is_wall(p.kind[i]) ? 0.0 : parabola(p.y[i], channel.centre_y, W, U);
  const double h = W / across;
  const auto interpolator = coupling::ParticleInterpolator::of_fluid(p, fill.domain, sph::KernelType::quintic_spline, h);
  const auto profile = coupling::interpolate_profile(coupling::section_points(channel, 7e-6, 16), interpolator,
                                                     coupling::ParticleInterpolator::fluid_values(p, p.vx),
                                                     coupling::ParticleInterpolator::fluid_values(p, p.vy),
                                                     coupling::InterpolationMethod::moving_least_squares);
  double error = 0.0;
  for (std::size_t k = 0; k < profile.y.size(); ++k) {
    error = std::max(error, std::abs(profile.u[k] - parabola(profile.y[k], channel.centre_y, W, U)) / U);
    EXPECT_EQ(profile.v[k], 0.0);
  }
  *flow_rate_error = std::abs(profile.flow_rate() / (2.0 / 3.0 * U * W) - 1.0);
  return error;
}

TEST(VelocityProfile, InterpolatedFromParticlesConvergesAtSecondOrder) {
  double q10, q20;
  const double e10 = interpolated_profile_error(10, &q10), e20 = interpolated_profile_error(20, &q20);
  // MLS with a linear basis misses a parabola by f'' / 2 times the weights' second moment, O(h^2);
  // next to the walls, where the support is one-sided, by somewhat more.
  std::printf("max error %.3e, %.3e; flow rate %.3e, %.3e\n", e10, e20, q10, q20);
  EXPECT_LT(e10, 3e-2);
  EXPECT_GT(std::log2(e10 / e20), 1.7);
  EXPECT_GT(std::log2(q10 / q20), 1.7);
  EXPECT_LT(q20, 1e-2);
}

TEST(VelocityProfile, RefusesAPointWithoutParticlesInItsSupport) {
  const auto channel = coupling::ChannelGeometry::straight(10e-6, 20e-6);
  sph::Particles p;
  p.add(sph::Kind::fluid, 1e-6, 1e-6, 1e-9, 1e3, 1e-3);
  const sph::Domain domain{0.0, 20e-6, -1e-6, 11e-6, false};
  const auto interpolator = coupling::ParticleInterpolator::of_fluid(p, domain, sph::KernelType::quintic_spline, 1e-6);
  EXPECT_THROW(coupling::interpolate_profile(coupling::section_points(channel, 10e-6, 4), interpolator, {1.0}, {0.0},
                                             coupling::InterpolationMethod::shepard),
               std::runtime_error);
}

}  // namespace
