// SPH fields at arbitrary points (coupling/particle_interpolation): Shepard weights reproduce
// constants, the moving-least-squares weights linear fields, also next to a wall where the
// particles lie on one side of the point; and what happens where the particles give too little.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/particle_interpolation.h"

namespace {

using coupling::InterpolationMethod;
using coupling::ParticleInterpolator;

// A jittered lattice of spacing dx on [0, 1) x [0, 0.5], periodic in x, bounded in y.
struct Cloud {
  sph::Domain domain{0.0, 1.0, 0.0, 0.5, false};
  double dx = 0.05;
  std::vector<double> x, y, volume;
  Cloud() {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 10; ++j) {
        x.push_back(domain.wrap_x((i + 0.5 + jitter(random)) * dx));
        y.push_back((j + 0.5 + jitter(random)) * dx);
        volume.push_back(dx * dx * (1.0 + 0.3 * jitter(random)));
      }
  }
  ParticleInterpolator interpolator() const {
    return ParticleInterpolator(domain, sph::KernelType::quintic_spline, 1.2 * dx, x, y, volume);
  }
  std::vector<double> field(double a, double b, double c) const {  // a + b x + c y
    std::vector<double> f;
    for (std::size_t k = 0; k < x.size(); ++k) f.push_back(a + b * x[k] + c * y[k]);
    return f;
  }
};

TEST(ParticleInterpolation, ShepardReproducesConstantsEverywhere) {
  const Cloud cloud;
  const ParticleInterpolator interpolator = cloud.interpolator();
  const std::vector<double> constant = cloud.field(3.5, 0.0, 0.0);
  for (double px : {0.0, 0.31, 0.99})
    for (double py : {0.0, 0.02, 0.25, 0.5}) {
      const auto s = interpolator.stencil(px, py, InterpolationMethod::shepard);
      ASSERT_FALSE(s.empty());
      EXPECT_EQ(s.method, InterpolationMethod::shepard);
      EXPECT_NEAR(s.apply(constant), 3.5, 1e-14) << px << ", " << py;
    }
}

TEST(ParticleInterpolation, MovingLeastSquaresReproducesLinearFieldsAlsoAtTheWall) {
  const Cloud cloud;
  const ParticleInterpolator interpolator = cloud.interpolator();
  const std::vector<double> linear = cloud.field(1.0, 2.0, -5.0);
  double shepard_error = 0.0;
  // Away from the periodic seam (the field is not periodic); y = 0 and 0.5 are the cloud's edges.
  for (double px : {0.3, 0.47, 0.7})
    for (double py : {0.0, 0.01, 0.2, 0.5}) {
      const auto s = interpolator.stencil(px, py, InterpolationMethod::moving_least_squares);
      ASSERT_EQ(s.method, InterpolationMethod::moving_least_squares);
      EXPECT_NEAR(s.apply(linear), 1.0 + 2.0 * px - 5.0 * py, 1e-12) << px << ", " << py;
      const double exact = 1.0 + 2.0 * px - 5.0 * py;
      shepard_error = std::max(shepard_error,
                               std::abs(interpolator.stencil(px, py, InterpolationMethod::shepard).apply(linear) - exact));
    }
  // Shepard does not: at the edges its one-sided support biases it by a fraction of the spacing.
  EXPECT_GT(shepard_error, 0.05);
}

TEST(ParticleInterpolation, UsesTheMinimumImageAcrossThePeriodicSeam) {
  const Cloud cloud;
  const ParticleInterpolator interpolator = cloud.interpolator();
  // A field linear in the minimum-image distance from x = 0: particles near x = 1 carry
  // f = 1 + 2 (x - 1). MLS reproduces f(0) = 1 only if they enter at their minimum image.
  std::vector<double> f;
  for (std::size_t k = 0; k < cloud.x.size(); ++k) f.push_back(1.0 + 2.0 * cloud.domain.minimum_image_dx(cloud.x[k]));
  const auto at_seam = interpolator.stencil(0.0, 0.25, InterpolationMethod::moving_least_squares);
  const auto wrapped = interpolator.stencil(1.0, 0.25, InterpolationMethod::moving_least_squares);
  EXPECT_EQ(at_seam.particle, wrapped.particle);
  bool both_sides = false;
  for (std::uint32_t j : at_seam.particle) both_sides |= cloud.x[j] > 0.5;
  EXPECT_TRUE(both_sides);
  EXPECT_NEAR(at_seam.apply(f), 1.0, 1e-12);
}

TEST(ParticleInterpolation, FallsBackToShepardOnALineAndIsEmptyFarFromParticles) {
  const sph::Domain domain{0.0, 1.0, 0.0, 1.0, false};
  std::vector<double> x, y, volume;
  for (int i = 0; i < 10; ++i) x.push_back(0.1 * i), y.push_back(0.5), volume.push_back(0.01);
  const ParticleInterpolator line(domain, sph::KernelType::wendland_c2, 0.1, x, y, volume);
  const auto s = line.stencil(0.45, 0.5, InterpolationMethod::moving_least_squares);
  EXPECT_EQ(s.method, InterpolationMethod::shepard);  // the moment matrix is singular in y
  EXPECT_NEAR(s.apply(std::vector<double>(10, 2.0)), 2.0, 1e-14);
  EXPECT_TRUE(line.stencil(0.45, 0.95, InterpolationMethod::moving_least_squares).empty());
  EXPECT_THROW(ParticleInterpolator(domain, sph::KernelType::wendland_c2, 0.0, x, y, volume), std::invalid_argument);
  EXPECT_THROW(ParticleInterpolator(domain, sph::KernelType::wendland_c2, 0.1, x, {0.5}, volume), std::invalid_argument);
}

TEST(ParticleInterpolation, OfFluidTakesEveryParticleButTheWalls) {
  sph::Particles p;
  p.add(sph::Kind::fluid, 0.1, 0.1, 2.0, 1.0, 1.0);
  p.add(sph::Kind::wall, 0.2, 0.0, 2.0, 1.0, 1.0);
  p.add(sph::Kind::cytoplasm, 0.3, 0.1, 2.0, 4.0, 1.0);
  p.add(sph::Kind::membrane, 0.4, 0.1, 2.0, 1.0, 1.0);
  p.vx = {1.0, 2.0, 3.0, 4.0};
  const sph::Domain domain{0.0, 1.0, -0.1, 0.3, false};
  const ParticleInterpolator interpolator = ParticleInterpolator::of_fluid(p, domain, sph::KernelType::cubic_spline, 0.05);
  EXPECT_EQ(interpolator.size(), 3u);
  EXPECT_EQ(ParticleInterpolator::fluid_values(p, p.vx), (std::vector<double>{1.0, 3.0, 4.0}));
  // Alone in its support, the cytoplasm particle's value comes back exactly.
  EXPECT_DOUBLE_EQ(interpolator.stencil(0.3, 0.1, InterpolationMethod::shepard).apply({1.0, 3.0, 4.0}), 3.0);
}

}  // namespace
