// The finite-element immersed-boundary capsule (coupling/immersed_capsule.h): without markers'
// forces the channel flow is the exact Poiseuille profile; a capsule stretched at rest relaxes back
// towards its rest shape in place, keeping its area; an inflated one holds its area, leaking less on
// finer meshes; a small stiff capsule on the centreline of Poiseuille flow moves at nearly the
// centreline velocity; bad parameters are refused by name. With a viscosity contrast: a very
// viscous drop moves almost rigidly (its strain rate falls as 1/lambda), the GMRES solves from an
// earlier factorisation give the direct solve's velocity, and a viscous capsule relaxes more slowly.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "reference_fem/channel_flow.h"
#include "coupling/immersed_capsule.h"

namespace {

constexpr double pi = 3.14159265358979323846;

// An ellipse of semi-axes (a, b) about (cx, cy), n markers counterclockwise.
sph::Contour ellipse(double cx, double cy, double a, double b, int n) {
  sph::Contour c;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * pi * k / n;
    c.x.push_back(cx + a * std::cos(t));
    c.y.push_back(cy + b * std::sin(t));
  }
  return c;
}

// The same ellipse with its n markers at equal arc length (what the springs of a circle's ring
// would give it), from a fine polygon.
sph::Contour ellipse_equal_arcs(double cx, double cy, double a, double b, int n) {
  const sph::Contour fine = ellipse(cx, cy, a, b, 100 * n);
  std::vector<double> s(1, 0.0);
  for (std::size_t k = 0; k < fine.size(); ++k) {
    const std::size_t next = (k + 1) % fine.size();
    s.push_back(s.back() + std::hypot(fine.x[next] - fine.x[k], fine.y[next] - fine.y[k]));
  }
  sph::Contour c;
  std::size_t k = 0;
  for (int m = 0; m < n; ++m) {
    const double target = s.back() * m / n;
    while (s[k + 1] < target) ++k;
    const double f = (target - s[k]) / (s[k + 1] - s[k]);
    const std::size_t next = (k + 1) % fine.size();
    c.x.push_back(fine.x[k] + f * (fine.x[next] - fine.x[k]));
    c.y.push_back(fine.y[k] + f * (fine.y[next] - fine.y[k]));
  }
  return c;
}

// A 20 x 10 um channel, plasma viscosity; linear springs and bending of the physiological order.
coupling::CapsuleParameters channel(double body_force_density) {
  coupling::CapsuleParameters p;
  p.period = 20e-6;
  p.width = 10e-6;
  p.viscosity = 1.2e-3;
  p.body_force_density = body_force_density;
  p.laws.spring = sph::SpringLaw::linear;
  p.laws.spring_constant = 5e-6 / 0.5e-6;  // E_s = 5e-6 N/m at l0 about 0.5 um
  p.laws.bending_modulus = 2e-19;
  p.cells_across = 16;
  return p;
}

TEST(ImmersedCapsule, WithoutMembraneForcesTheFlowIsThePoiseuilleProfile) {
  // Markers with no law carry no force: the flow is rho F y (W - y) / (2 mu), which Q2 holds exactly.
  coupling::CapsuleParameters p = channel(1e4);
  p.laws = sph::MembraneLaws{};
  p.laws.spring = sph::SpringLaw::none;
  p.rest = ellipse(10e-6, 5e-6, 2e-6, 2e-6, 24);
  const coupling::ImmersedCapsule capsule(p);
  const double u_max = p.body_force_density * p.width * p.width / (8.0 * p.viscosity);
  const auto u = capsule.velocity_at({{3e-6, 5e-6}, {17.3e-6, 1.1e-6}, {0.0, 9e-6}});
  for (const auto& [point, value] : std::vector<std::pair<double, double>>{{5e-6, u[0][0]}, {1.1e-6, u[1][0]},
                                                                          {9e-6, u[2][0]}}) {
    const double exact = p.body_force_density * point * (p.width - point) / (2.0 * p.viscosity);
    EXPECT_NEAR(value, exact, 1e-9 * u_max) << "y = " << point;
  }
  EXPECT_NEAR(u[0][1], 0.0, 1e-9 * u_max);
}

TEST(ImmersedCapsule, AStretchedCapsuleAtRestRelaxesInPlace) {
  // A 2D ring of springs at (nearly) its rest perimeter and area has a whole family of shapes
  // to choose from: bending restores the circle, over mu R^3 / kb (0.5 ms at 100x the
  // physiological modulus).
  coupling::CapsuleParameters p = channel(0.0);
  p.laws.bending_modulus *= 100.0;
  p.cells_across = 12;
  p.rest = ellipse(10e-6, 5e-6, 2e-6, 2e-6, 16);     // a circle, perimeter 12.6 um: l0 = 0.79 um
  p.initial = ellipse_equal_arcs(10e-6, 5e-6, 2.4e-6, 1.667e-6, 16);  // the same area, stretched along x
  coupling::ImmersedCapsule capsule(p);
  const double stretch = p.initial.extent_x() / p.initial.extent_y();
  capsule.advance_to(2e-3);
  const sph::Contour& c = capsule.contour();
  const double relaxed = c.extent_x() / c.extent_y();
  // Measured: 1.440 -> 1.050 in 298 steps of 6.7e-6 s, the area 1.0e-3 larger (Q2/Q1: 2.6%).
  EXPECT_LT(relaxed - 1.0, 0.2 * (stretch - 1.0)) << "aspect ratio " << stretch << " -> " << relaxed;
  EXPECT_GT(relaxed, 0.99) << "not past the circle";
  EXPECT_LT(std::abs(c.area() / p.initial.area() - 1.0), 5e-3);
  double cx = 0.0, cy = 0.0;
  c.centroid(cx, cy);
  EXPECT_NEAR(cx, 10e-6, 1e-9);
  EXPECT_NEAR(cy, 5e-6, 1e-9);
}

// The relative area an inflated capsule has lost at t = 1 ms: the ring stretched 5% all round
// (radius 2 um at rest, 2.1 um at t = 0), markers at half the mesh spacing.
double inflated_capsule_leak(int cells_across, int markers) {
  coupling::CapsuleParameters p = channel(0.0);
  p.cells_across = cells_across;
  p.rest = ellipse(10e-6, 5e-6, 2e-6, 2e-6, markers);
  p.initial = ellipse(10e-6, 5e-6, 2.1e-6, 2.1e-6, markers);
  coupling::ImmersedCapsule capsule(p);
  capsule.advance_to(1e-3);
  return 1.0 - capsule.contour().area() / p.initial.area();
}

TEST(ImmersedCapsule, AnInflatedCapsuleHoldsItsAreaAgainstItsTensionAndLeaksLessOnFinerMeshes) {
  // The springs pull inwards, the pressure inside takes the tension (Laplace: the jump is T / R)
  // and nothing should move; what the area loses is the immersed boundary method's leak through
  // the discrete velocity. Measured at 1 ms: 4.3e-4 at 12 cells across (32 markers) and 3.6e-5 at
  // 24 (64 markers): the leak falls at about third order in h (Q2/P1disc, the strain-rate form
  // 2 mu e(u):e(v); with mu grad u:grad v it leaked 7.1e-4 and 5.6e-5, and Q2/Q1 1.5e-3).
  const double coarse = inflated_capsule_leak(12, 32), fine = inflated_capsule_leak(24, 64);
  EXPECT_GT(coarse, 0.0);
  EXPECT_LT(coarse, 1e-3);
  EXPECT_LT(fine, 0.15 * coarse) << coarse << " -> " << fine;
}

TEST(ImmersedCapsule, ASmallStiffCapsuleOnTheCentrelineMovesAtNearlyTheCentrelineVelocity) {
  // Radius 0.1 W: the Poiseuille profile's curvature over the capsule slows it by about
  // (a / W)^2 x 4 / 3 of U_max (Faxen, 2D), a few per cent with the walls.
  coupling::CapsuleParameters p = channel(1e4);
  p.laws.spring_constant *= 100.0;
  p.laws.bending_modulus *= 100.0;
  p.rest = ellipse(10e-6, 5e-6, 1e-6, 1e-6, 16);
  coupling::ImmersedCapsule capsule(p);
  const double u_max = p.body_force_density * p.width * p.width / (8.0 * p.viscosity);
  capsule.advance_to(20.0 * capsule.time_step());
  const auto u = capsule.mean_velocity();
  EXPECT_LT(u[0], u_max);
  EXPECT_GT(u[0], 0.9 * u_max);
  EXPECT_NEAR(u[1], 0.0, 1e-6 * u_max);
}

// The strain rate (e_xx, e_xy) at (x, y) from central differences of the FE velocity.
std::array<double, 2> strain_rate(const coupling::ImmersedCapsule& capsule, double x, double y, double d) {
  const auto u = capsule.velocity_at({{x + d, y}, {x - d, y}, {x, y + d}, {x, y - d}});
  const double dudx = (u[0][0] - u[1][0]) / (2 * d), dudy = (u[2][0] - u[3][0]) / (2 * d);
  const double dvdx = (u[0][1] - u[1][1]) / (2 * d);
  return {dudx, 0.5 * (dudy + dvdx)};
}

TEST(ImmersedCapsule, AVeryViscousDropInPoiseuilleFlowMovesAlmostRigidly) {
  // A force-free circle of radius 1.5 um centred 1.5 um below the centreline, where the
  // undisturbed shear strain rate e_xy is rho F (W - 2 y) / (4 mu) = 6.25 1/s. Inside a drop lambda
  // times as viscous as its surroundings in a linear flow the strain rate is uniform and 2 / (1 +
  // lambda) of the undisturbed one (the 2D circular inclusion, incompressible), so at lambda = 50
  // it is 3.9% and the drop nearly moves as a rigid body. Measured at the centre, 16 cells across:
  // lambda = 1 gives 6.25 1/s (exact), lambda = 50 gives 0.2455 (3.93%; the Poiseuille flow's
  // curvature and the walls hardly enter at the centre).
  coupling::CapsuleParameters p = channel(1e4);
  p.laws = sph::MembraneLaws{};
  p.laws.spring = sph::SpringLaw::none;
  p.rest = ellipse(10e-6, 3.5e-6, 1.5e-6, 1.5e-6, 24);
  const double undisturbed = p.body_force_density * (p.width - 2 * 3.5e-6) / (4.0 * p.viscosity);
  const coupling::ImmersedCapsule plain(p);
  const auto e1 = strain_rate(plain, 10e-6, 3.5e-6, 0.2e-6);
  EXPECT_NEAR(e1[1], undisturbed, 1e-6 * undisturbed);
  EXPECT_NEAR(e1[0], 0.0, 1e-6 * undisturbed);
  p.viscosity_ratio = 50.0;
  const coupling::ImmersedCapsule viscous(p);
  const auto e50 = strain_rate(viscous, 10e-6, 3.5e-6, 0.2e-6);
  EXPECT_NEAR(e50[1], 2.0 / (1.0 + 50.0) * undisturbed, 0.1 * 2.0 / (1.0 + 50.0) * undisturbed) << e50[1];
  EXPECT_LT(std::abs(e50[0]), 0.02 * undisturbed) << e50[0];
}

TEST(ImmersedCapsule, WithAContrastTheKrylovSolvesFromAnEarlierFactorisationGiveTheDirectSolve) {
  // A capsule advected 1 ms (29 solves, each from a factorisation of an earlier operator:
  // measured 101 GMRES iterations and one refactorisation) against a new capsule started at its
  // contour, whose first solve is preconditioned by the factorisation of its own operator: they
  // differ by 5.1e-9 of the largest velocity (GMRES stops at a residual of 1e-8 of the
  // right-hand side's).
  coupling::CapsuleParameters p = channel(1e4);
  p.viscosity_ratio = 5.0;
  p.cells_across = 12;
  p.rest = ellipse(10e-6, 4e-6, 2e-6, 1.5e-6, 24);
  coupling::ImmersedCapsule moving(p);
  moving.advance_to(1e-3);
  EXPECT_GT(moving.krylov_iterations(), moving.steps());
  EXPECT_GE(moving.factorisations(), 1);
  coupling::CapsuleParameters q = p;
  q.initial = moving.contour();
  const double period = q.period;
  for (double& x : q.initial.x) x -= period * std::floor(x / period);  // markers inside the period
  coupling::ImmersedCapsule fresh(q);
  const auto a = moving.marker_velocities(), b = fresh.marker_velocities();
  double largest = 0.0, difference = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    largest = std::max(largest, std::hypot(b[k][0], b[k][1]));
    difference = std::max(difference, std::hypot(a[k][0] - b[k][0], a[k][1] - b[k][1]));
  }
  EXPECT_LT(difference, 1e-8 * largest) << "factorisations " << moving.factorisations() << ", iterations "
                                        << moving.krylov_iterations() << " in " << moving.steps() << " steps";
}

TEST(ImmersedCapsule, AMoreViscousCapsuleRelaxesMoreSlowly) {
  // The stretched capsule above, inside 5x as viscous as outside: the relaxation rate of a 2D
  // drop's shape mode goes with 1 / (mu_out + mu_in) (about), so after the same 0.5 ms the viscous
  // capsule is further from the circle, and both keep their area and place. Measured: aspect
  // ratio - 1 from 0.440 to 0.175 (lambda = 1) and to 0.292 (lambda = 5).
  coupling::CapsuleParameters p = channel(0.0);
  p.laws.bending_modulus *= 100.0;
  p.cells_across = 12;
  p.rest = ellipse(10e-6, 5e-6, 2e-6, 2e-6, 16);
  p.initial = ellipse_equal_arcs(10e-6, 5e-6, 2.4e-6, 1.667e-6, 16);
  auto relaxed = [](const coupling::CapsuleParameters& parameters, double t) {
    coupling::ImmersedCapsule capsule(parameters);
    capsule.advance_to(t);
    const sph::Contour& c = capsule.contour();
    EXPECT_LT(std::abs(c.area() / parameters.initial.area() - 1.0), 5e-3);
    double cx = 0.0, cy = 0.0;
    c.centroid(cx, cy);
    EXPECT_NEAR(cx, 10e-6, 1e-9);
    EXPECT_NEAR(cy, 5e-6, 1e-9);
    return c.extent_x() / c.extent_y() - 1.0;
  };
  const double stretch = p.initial.extent_x() / p.initial.extent_y() - 1.0;
  const double plain = relaxed(p, 5e-4);
  p.viscosity_ratio = 5.0;
  const double viscous = relaxed(p, 5e-4);
  EXPECT_LT(plain, viscous) << "lambda = 1: " << plain << ", lambda = 5: " << viscous;
  EXPECT_LT(viscous, stretch) << "it relaxes";
}

TEST(ImmersedCapsule, RefusesBadParametersNamingThem) {
  auto refused = [](coupling::CapsuleParameters p, const std::string& name) {
    try {
      coupling::ImmersedCapsule capsule(p);
      ADD_FAILURE() << name << " not refused";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  };
  coupling::CapsuleParameters good = channel(1e4);
  good.rest = ellipse(10e-6, 5e-6, 2e-6, 2e-6, 24);
  auto p = good;
  p.viscosity = 0.0;
  refused(p, "viscosity");
  p = good;
  p.viscosity_ratio = 0.0;
  refused(p, "viscosity_ratio");
  p = good;
  p.viscosity_band = 0.1;
  refused(p, "viscosity_band");
  p = good;
  p.rest = ellipse(10e-6, 5e-6, 2e-6, 2e-6, 2);
  refused(p, "rest contour size");
  p = good;
  std::reverse(p.rest.x.begin(), p.rest.x.end());
  std::reverse(p.rest.y.begin(), p.rest.y.end());
  refused(p, "rest contour area");
  p = good;
  p.laws.area_modulus = 2e4;
  refused(p, "area_modulus");
  p = good;
  p.rest = ellipse(10e-6, 8.5e-6, 2e-6, 2e-6, 24);
  refused(p, "marker y");
}

}  // namespace

int main(int argc, char** argv) {
  reference_fem::MpiSession mpi(argc, argv);  // deal.II is built with MPI
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
