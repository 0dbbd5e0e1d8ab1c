// The membrane laws (sph/membrane.h): each force is the negative gradient of its energy (central
// differences), the internal forces sum to zero and exert no torque (momentum and angular
// momentum), the rest shape is force-free, the worm-like chain is stress-free at rest with the
// linear spring's small-strain stiffness (with its power law too, which alone resists an edge's
// collapse without bound), a ring across the periodic seam feels the same forces,
// leaked particles are counted on both sides of the membrane.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/membrane.h"

namespace {

constexpr double period = 40e-6;

struct Ring {
  sph::Particles particles;
  sph::Domain domain{0.0, period, -10e-6, 10e-6, false};
  std::vector<std::uint32_t> index;
};

// n membrane particles on an ellipse of semi-axes a, b about (cx, 0), radially jittered by
// `jitter` of a.
Ring ring(int n, double a, double b, double cx, double jitter, unsigned seed = 3) {
  Ring r;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * M_PI * k / n, s = 1.0 + u(random);
    double x = cx + s * a * std::cos(phi);
    x -= period * std::floor(x / period);
    const std::size_t i = r.particles.add(sph::Kind::membrane, x, s * b * std::sin(phi), 2.5e-10, 1e3, 1e-3);
    r.particles.ring[i] = k;
  }
  sph::ring_particles(r.particles, n, r.index);
  return r;
}

sph::MembraneLaws all_laws(sph::SpringLaw spring) {
  sph::MembraneLaws laws;
  laws.spring = spring;
  laws.spring_constant = 8e3;
  laws.bending_modulus = 2e-19;
  laws.area_modulus = 50.0;
  laws.perimeter_modulus = 4e-3;
  return laws;
}

// The forces (N/m) the membrane laws put on each ring particle.
std::vector<double> forces(Ring& r, const sph::Membrane& m, double* stiffness = nullptr) {
  sph::Particles& p = r.particles;
  std::fill(p.ax.begin(), p.ax.end(), 0.0);
  std::fill(p.ay.begin(), p.ay.end(), 0.0);
  const double k = sph::add_membrane_forces(p, r.index, m, r.domain);
  if (stiffness) *stiffness = k;
  std::vector<double> f;
  for (std::uint32_t i : r.index) {
    f.push_back(p.ax[i] * p.m[i]);
    f.push_back(p.ay[i] * p.m[i]);
  }
  return f;
}

class MembraneLawsTest : public ::testing::TestWithParam<sph::SpringLaw> {};

TEST_P(MembraneLawsTest, ForcesAreTheNegativeEnergyGradient) {
  // Rest state: an ellipse; current state: a jittered, larger one (every law is loaded).
  Ring rest = ring(24, 3e-6, 1.5e-6, 20e-6, 0.0);
  const sph::Membrane m = sph::make_membrane(sph::membrane_contour(rest.particles, rest.index, rest.domain),
                                             all_laws(GetParam()));
  Ring now = ring(24, 3.15e-6, 1.6e-6, 20e-6, 0.03);
  const std::vector<double> f = forces(now, m);
  double scale = 0.0;
  for (double v : f) scale = std::max(scale, std::abs(v));
  const double h = 1e-12;  // m
  for (std::size_t k = 0; k < now.index.size(); ++k) {
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<double>& coordinate = axis == 0 ? now.particles.x : now.particles.y;
      const std::uint32_t i = now.index[k];
      const double saved = coordinate[i];
      coordinate[i] = saved + h;
      const double e_plus = sph::membrane_energy(now.particles, now.index, m, now.domain);
      coordinate[i] = saved - h;
      const double e_minus = sph::membrane_energy(now.particles, now.index, m, now.domain);
      coordinate[i] = saved;
      EXPECT_NEAR(f[2 * k + axis], -(e_plus - e_minus) / (2.0 * h), 1e-6 * scale) << "ring position " << k;
    }
  }
}

TEST_P(MembraneLawsTest, InternalForcesSumToZeroAndExertNoTorque) {
  Ring rest = ring(30, 3e-6, 1.2e-6, 20e-6, 0.0);
  const sph::Membrane m = sph::make_membrane(sph::membrane_contour(rest.particles, rest.index, rest.domain),
                                             all_laws(GetParam()));
  Ring now = ring(30, 3.3e-6, 1.0e-6, 20e-6, 0.05, 17);
  const std::vector<double> f = forces(now, m);
  const sph::Contour c = sph::membrane_contour(now.particles, now.index, now.domain);
  double fx = 0.0, fy = 0.0, torque = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    fx += f[2 * k];
    fy += f[2 * k + 1];
    torque += (c.x[k] - 20e-6) * f[2 * k + 1] - c.y[k] * f[2 * k];
    scale += std::hypot(f[2 * k], f[2 * k + 1]);
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(std::abs(fx), 1e-13 * scale);
  EXPECT_LT(std::abs(fy), 1e-13 * scale);
  EXPECT_LT(std::abs(torque), 1e-13 * scale * 3e-6);
}

TEST_P(MembraneLawsTest, RestShapeIsForceFree) {
  Ring rest = ring(24, 3e-6, 1.5e-6, 20e-6, 0.02);
  const sph::Membrane m = sph::make_membrane(sph::membrane_contour(rest.particles, rest.index, rest.domain),
                                             all_laws(GetParam()));
  // Round-off of l - l0 with l ~ 1e-6 m: a force scale k l0 times 1e-12.
  const double force_scale = m.laws.spring_constant * m.rest_length[0];
  for (double v : forces(rest, m)) EXPECT_NEAR(v, 0.0, 1e-12 * force_scale);
  EXPECT_NEAR(sph::membrane_energy(rest.particles, rest.index, m, rest.domain), 0.0,
              1e-24 * force_scale * m.rest_length[0]);
}

TEST_P(MembraneLawsTest, RingAcrossThePeriodicSeamFeelsTheSameForces) {
  Ring rest = ring(24, 3e-6, 1.5e-6, 20e-6, 0.0);
  const sph::Membrane m = sph::make_membrane(sph::membrane_contour(rest.particles, rest.index, rest.domain),
                                             all_laws(GetParam()));
  Ring middle = ring(24, 3.2e-6, 1.4e-6, 20e-6, 0.03), seam = ring(24, 3.2e-6, 1.4e-6, 1e-6, 0.03);
  const std::vector<double> a = forces(middle, m), b = forces(seam, m);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-9 * std::abs(a[k]) + 1e-20);
}

INSTANTIATE_TEST_SUITE_P(SpringLaws, MembraneLawsTest,
                         ::testing::Values(sph::SpringLaw::linear, sph::SpringLaw::worm_like_chain,
                                           sph::SpringLaw::worm_like_chain_power),
                         [](const auto& info) { return sph::to_string(info.param); });

TEST(MembraneLaws, WormLikeChainHasTheLinearSmallStrainStiffnessAndStiffens) {
  // Two-particle "ring" edges are awkward; use a regular polygon stretched uniformly.
  Ring rest = ring(32, 3e-6, 3e-6, 20e-6, 0.0);
  sph::MembraneLaws linear;
  linear.spring_constant = 8e3;
  sph::MembraneLaws wlc = linear;
  wlc.spring = sph::SpringLaw::worm_like_chain;
  const sph::Contour c0 = sph::membrane_contour(rest.particles, rest.index, rest.domain);
  const sph::Membrane ml = sph::make_membrane(c0, linear), mw = sph::make_membrane(c0, wlc);
  auto radial_force = [&](double stretch, const sph::Membrane& m) {
    Ring r = ring(32, 3e-6 * stretch, 3e-6 * stretch, 20e-6, 0.0);
    return forces(r, m)[0];  // ring position 0 sits on the x axis: the force is radial, inwards
  };
  const double small = 1.0 + 1e-6;
  EXPECT_NEAR(radial_force(small, mw) / radial_force(small, ml), 1.0, 1e-5);
  EXPECT_GT(radial_force(1.5, mw) / radial_force(1.5, ml), 1.5);  // stiffens towards l_max = 2.2 l0
  EXPECT_LT(radial_force(small, ml), 0.0);
}

TEST(MembraneLaws, WormLikeChainWithPowerLawResistsCollapseWithoutBound) {
  // A regular polygon shrunk uniformly: every edge compressed alike, the force on ring position 0
  // radial; springs alone, so that the spring law is all that acts.
  Ring rest = ring(32, 3e-6, 3e-6, 20e-6, 0.0);
  sph::MembraneLaws linear;
  linear.spring_constant = 8e3;
  sph::MembraneLaws wlc = linear, power = linear;
  wlc.spring = sph::SpringLaw::worm_like_chain;
  power.spring = sph::SpringLaw::worm_like_chain_power;
  const sph::Contour c0 = sph::membrane_contour(rest.particles, rest.index, rest.domain);
  const sph::Membrane ml = sph::make_membrane(c0, linear), mw = sph::make_membrane(c0, wlc),
                      mp = sph::make_membrane(c0, power);
  auto outward_force = [&](double stretch, const sph::Membrane& m) {
    Ring r = ring(32, 3e-6 * stretch, 3e-6 * stretch, 20e-6, 0.0);
    return forces(r, m)[0];
  };
  // The same small-strain stiffness as the linear spring, either side of rest.
  for (double strain : {1e-6, -1e-6}) EXPECT_NEAR(outward_force(1.0 + strain, mp) / outward_force(1.0 + strain, ml), 1.0, 1e-5);
  // Compressed to a tenth, the chain's push is bounded (k_wlc f(x0), less than k l0) while the
  // power law's grows as (l0 / l)^2, a hundredfold; stretched, it stiffens towards l_max = 2.2 l0
  // as the chain does (about 28 times the linear tension at 2.1 l0).
  const double linear_push = outward_force(0.1, ml), chain_push = outward_force(0.1, mw), power_push = outward_force(0.1, mp);
  EXPECT_GT(linear_push, 0.0);
  EXPECT_LT(chain_push, linear_push);
  EXPECT_GT(power_push, 20.0 * linear_push);
  EXPECT_GT(outward_force(0.01, mp), 50.0 * power_push);
  EXPECT_GT(outward_force(1.5, mp) / outward_force(1.5, ml), 1.0);
  EXPECT_GT(outward_force(2.1, mp) / outward_force(2.1, ml), 10.0);
}

TEST(MembraneLaws, StiffnessBoundGrowsWithTheModuli) {
  Ring rest = ring(24, 3e-6, 1.5e-6, 20e-6, 0.0);
  const sph::Contour c0 = sph::membrane_contour(rest.particles, rest.index, rest.domain);
  sph::MembraneLaws soft = all_laws(sph::SpringLaw::linear), stiff = soft;
  stiff.spring_constant *= 10.0;
  double k_soft = 0.0, k_stiff = 0.0;
  forces(rest, sph::make_membrane(c0, soft), &k_soft);
  forces(rest, sph::make_membrane(c0, stiff), &k_stiff);
  EXPECT_GE(k_soft, 4.0 * soft.spring_constant);
  EXPECT_GT(k_stiff, 9.0 * k_soft);
}

TEST(MembraneRing, MissingOrRepeatedRingPositionsAreRefused) {
  Ring r = ring(8, 3e-6, 1.5e-6, 20e-6, 0.0);
  std::vector<std::uint32_t> index;
  EXPECT_THROW(sph::ring_particles(r.particles, 9, index), std::invalid_argument);
  r.particles.ring[3] = 2;
  EXPECT_THROW(sph::ring_particles(r.particles, 8, index), std::invalid_argument);
}

TEST(MembraneRing, LeakedParticlesAreCountedOnBothSides) {
  Ring r = ring(40, 3e-6, 1.5e-6, 1e-6, 0.0);  // across the seam
  sph::Particles& p = r.particles;
  p.add(sph::Kind::cytoplasm, 1e-6, 0.0, 1.0, 1e3, 1e-3);                 // inside: fine
  p.add(sph::Kind::fluid, 10e-6, 0.0, 1.0, 1e3, 1e-3);                    // outside: fine
  p.add(sph::Kind::fluid, period - 1e-6, 0.2e-6, 1.0, 1e3, 1e-3);         // plasma inside, across the seam
  p.add(sph::Kind::cytoplasm, 1e-6, 1.45e-6 + 0.5e-6, 1.0, 1e3, 1e-3);    // cytoplasm outside
  p.add(sph::Kind::wall, 1e-6, 0.0, 1.0, 1e3, 1e-3);                      // walls are not tested
  const sph::LeakCount leaks =
      sph::leaked_particles(p, sph::membrane_contour(p, r.index, r.domain), r.domain);
  EXPECT_EQ(leaks.count, 2u);
  EXPECT_EQ(leaks.first_id, 42);
}

}  // namespace

TEST(MembraneDeformation, StrainOfAStretchedRingAndBendingOfACircle) {
  // A circle of radius R with theta0 = 0 (a straight rest line): every turning angle is 2 pi / n
  // and every edge the chord l0 = 2 R sin(pi / n), so B = n (2 pi / n)^2 / (2 l0)
  // = (pi / R) (pi / n) / sin(pi / n) exactly for the polygon, tending to the continuum's
  // (1/2) int kappa^2 ds = pi / R.
  const int n = 40;
  const double radius = 3e-6;
  Ring rest = ring(n, radius, radius, 20e-6, 0.0);
  sph::MembraneLaws straight;
  straight.bending_from_rest_shape = false;
  const sph::Membrane flat = sph::make_membrane(sph::membrane_contour(rest.particles, rest.index, rest.domain), straight);
  const sph::MembraneDeformation bent = sph::membrane_deformation(rest.particles, rest.index, flat, rest.domain);
  EXPECT_NEAR(bent.max_strain, 0.0, 1e-12);
  EXPECT_NEAR(bent.bending_measure * radius / M_PI, (M_PI / n) / std::sin(M_PI / n), 1e-12);

  // The same circle as the rest shape, then 2% larger: the strain of every edge is 0.02 and the
  // angles are unchanged (the ring is only scaled); across the periodic seam too.
  for (double cx : {20e-6, 0.5e-6}) {
    Ring at_rest = ring(n, radius, radius, cx, 0.0);
    Ring larger = ring(n, 1.02 * radius, 1.02 * radius, cx, 0.0);
    sph::MembraneLaws from_rest;
    const sph::Membrane rounded =
        sph::make_membrane(sph::membrane_contour(at_rest.particles, at_rest.index, at_rest.domain), from_rest);
    const sph::MembraneDeformation d = sph::membrane_deformation(larger.particles, larger.index, rounded, larger.domain);
    EXPECT_NEAR(d.max_strain, 0.02, 1e-12) << "centre " << cx;
    EXPECT_NEAR(d.bending_measure, 0.0, 1e-9 / radius) << "centre " << cx;
    // One particle pushed outwards by 10% of R: its two edges stretch, the largest strain is
    // theirs, and the ring bends there.
    Ring dented = ring(n, radius, radius, cx, 0.0);
    const std::uint32_t i = dented.index[5];
    const double phi = 2.0 * M_PI * 5 / n;
    dented.particles.x[i] += 0.1 * radius * std::cos(phi);
    dented.particles.y[i] += 0.1 * radius * std::sin(phi);
    const sph::MembraneDeformation e = sph::membrane_deformation(dented.particles, dented.index, rounded, dented.domain);
    const double l0 = 2.0 * radius * std::sin(M_PI / n);
    const double ax = radius * (std::cos(phi - 2.0 * M_PI / n) - 1.1 * std::cos(phi)),
                 ay = radius * (std::sin(phi - 2.0 * M_PI / n) - 1.1 * std::sin(phi));
    EXPECT_NEAR(e.max_strain, std::hypot(ax, ay) / l0 - 1.0, 1e-9) << "centre " << cx;
    EXPECT_GT(e.bending_measure, 0.0);
  }
}
