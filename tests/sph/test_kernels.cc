// Kernel normalisation, gradient and symmetry on lattices (docs/physics.md section 1, "Tests must
// check"), for every kernel at the smoothing ratios the studies use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "lattice_sums.h"
#include "sph/kernels.h"

namespace {

using sph_test::lattice_sums;

template <class Kernel>
class KernelTest : public ::testing::Test {};

using Kernels = ::testing::Types<sph::CubicSpline, sph::QuinticSpline, sph::WendlandC2>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, IntegratesToOneInThePlane) {
  // Radial quadrature of 2 pi r W(r) dr: the normalisation constant itself.
  const TypeParam kernel(0.7);
  const int n = 200000;
  double integral = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * kernel.radius() / n;
    integral += 2.0 * M_PI * r * kernel.value(r) * kernel.radius() / n;
  }
  EXPECT_NEAR(integral, 1.0, 1e-9);
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifferences) {
  const TypeParam kernel(1.3);
  for (double r = 0.05; r < kernel.radius(); r += 0.0371) {
    const double e = 1e-6;
    const double fd = (kernel.value(r + e) - kernel.value(r - e)) / (2.0 * e);
    EXPECT_NEAR(kernel.derivative(r), fd, 1e-7) << "r = " << r;
  }
  EXPECT_EQ(kernel.value(kernel.radius()), 0.0);
  EXPECT_EQ(kernel.derivative(kernel.radius() * 1.01), 0.0);
}

TYPED_TEST(KernelTest, LatticeSumsAreConsistentAtStudyRatios) {
  // At h / dx = 1.3 every kernel's lattice sum of W is 1 to within 1.1% (Wendland C2 is the
  // least accurate on lattices), and at these mirror-symmetric offsets the lattice gradient of a
  // constant vanishes as for any radial function (off them: the test below).
  for (double offset : {0.0, 0.25, 0.5}) {
    const auto s = lattice_sums<TypeParam>(1.3, offset, 0.0);
    EXPECT_NEAR(s.integral, 1.0, 0.011) << "offset " << offset;
    EXPECT_NEAR(s.gradient_y, 0.0, 1e-14);
    if (offset == 0.0 || offset == 0.5) {
      EXPECT_NEAR(s.gradient_x, 0.0, 1e-14);
    }
  }
}

// The largest lattice error of the gradient's moments around a point off every symmetry of the
// lattice (offsets (0.3, 0.17) and (0.11, 0.42) of a site, where no term cancels by mirror
// symmetry): |sum grad W|, |M_xx - 1|, |M_yy - 1| and |M_xy|.
template <class Kernel>
double gradient_moment_error(double h) {
  double largest = 0.0;
  for (const auto& [ox, oy] : {std::pair{0.3, 0.17}, std::pair{0.11, 0.42}}) {
    const auto s = lattice_sums<Kernel>(h, ox, oy);
    for (double e : {s.gradient_x, s.gradient_y, s.moment_xx - 1.0, s.moment_yy - 1.0, s.moment_xy})
      largest = std::max(largest, std::abs(e));
  }
  return largest;
}

TYPED_TEST(KernelTest, GradientMomentsOffTheLatticesSymmetriesApproachTheIdentity) {
  // Measured largest errors at h / dx = 1.3 and 2: cubic 1.67e-2 and 1.17e-3, quintic 6.3e-4 and
  // 7.6e-6, Wendland C2 2.78e-2 and 3.09e-3 (its lattice constant, docs/physics.md section 1);
  // the bounds twice those. A wrong derivative (another kernel's, a missing 1 / h) is off by O(1).
  double measured_13 = 0.0, measured_20 = 0.0;
  if constexpr (std::is_same_v<TypeParam, sph::CubicSpline>) measured_13 = 1.668e-2, measured_20 = 1.174e-3;
  if constexpr (std::is_same_v<TypeParam, sph::QuinticSpline>) measured_13 = 6.307e-4, measured_20 = 7.559e-6;
  if constexpr (std::is_same_v<TypeParam, sph::WendlandC2>) measured_13 = 2.776e-2, measured_20 = 3.086e-3;
  const double e13 = gradient_moment_error<TypeParam>(1.3), e20 = gradient_moment_error<TypeParam>(2.0);
  EXPECT_LT(e13, 2.0 * measured_13);
  EXPECT_LT(e20, 2.0 * measured_20);
  EXPECT_LT(e20, e13);  // a wider kernel is a finer quadrature
}

TEST(QuinticSpline, LatticeSumsAreAccurateForTheStudies) {
  // The studies' default (quintic, h = dx): W sums to 1 within 2e-4 and the second moment is 2
  // within 2.5e-3 (measured: 1.5e-4 and 2.1e-3 midway between sites), at and between sites.
  for (double offset : {0.0, 0.3, 0.5}) {
    const auto s = lattice_sums<sph::QuinticSpline>(1.0, offset, offset);
    EXPECT_NEAR(s.integral, 1.0, 2e-4) << "offset " << offset;
    EXPECT_NEAR(s.second_moment(), 2.0, 2.5e-3) << "offset " << offset;
  }
}

TEST(QuinticSpline, IsMorrisPiecewiseDefinitionWrittenWithoutBranches) {
  // Morris, Fox & Zhu 1997, eq. 3.40 of the thesis, range by range; the kernel sums the clamped
  // terms instead, which must give the same numbers, at the breakpoints q = 1, 2, 3 too.
  const double h = 0.8, alpha = 7.0 / (478.0 * M_PI * h * h);
  auto piecewise = [&](double q, bool gradient) {
    auto term = [&](double s) { return gradient ? -5.0 * std::pow(s, 4) / h : std::pow(s, 5); };
    if (q < 1.0) return alpha * (term(3.0 - q) - 6.0 * term(2.0 - q) + 15.0 * term(1.0 - q));
    if (q < 2.0) return alpha * (term(3.0 - q) - 6.0 * term(2.0 - q));
    if (q < 3.0) return alpha * term(3.0 - q);
    return 0.0;
  };
  const sph::QuinticSpline kernel(h);
  for (double q : {0.0, 0.2, 0.999999, 1.0, 1.000001, 1.5, 1.999999, 2.0, 2.000001, 2.7, 2.999999, 3.0, 3.5}) {
    // to rounding (std::pow against products) of W(0) = 66 alpha
    EXPECT_NEAR(kernel.value(q * h), piecewise(q, false), 1e-14 * 66.0 * alpha) << "q = " << q;
    EXPECT_NEAR(kernel.derivative(q * h), piecewise(q, true), 1e-14 * 66.0 * alpha / h) << "q = " << q;
  }
  EXPECT_EQ(kernel.value(3.0 * h), 0.0);
  EXPECT_EQ(kernel.derivative(4.0 * h), 0.0);
}

TYPED_TEST(KernelTest, PairsAreSymmetric) {
  // W_ij = W_ji and grad_i W_ij = -grad_j W_ji, exactly, for the same separation.
  const TypeParam kernel(0.9);
  for (double dx : {0.1, -0.37, 0.8}) {
    const double dy = 0.3, r = std::hypot(dx, dy), r_back = std::hypot(-dx, -dy);
    EXPECT_EQ(kernel.value(r), kernel.value(r_back));
    const double grad_i = kernel.derivative(r) / r * dx;                 // x component of grad_i W_ij
    const double grad_j = kernel.derivative(r_back) / r_back * (-dx);    // x component of grad_j W_ji
    EXPECT_EQ(grad_i, -grad_j);
  }
}

TEST(KernelType, NamesRoundTripAndUnknownNamesAreRefused) {
  for (auto t : {sph::KernelType::cubic_spline, sph::KernelType::quintic_spline, sph::KernelType::wendland_c2})
    EXPECT_EQ(sph::kernel_type_from_string(sph::to_string(t)), t);
  EXPECT_THROW(sph::kernel_type_from_string("gaussian_typo"), std::invalid_argument);
}

}  // namespace
