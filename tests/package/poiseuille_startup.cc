// A program outside the harness that uses its particle solver through the installed package
// (find_package(RbcSph), RbcSph::sph): the Poiseuille start-up of Morris, Fox & Zhu 1997
// (docs/physics.md section 2) at 20 particles across, with the start-up studies' default numerics
// (quintic spline at h = dx, summation density, Morris walls, the equation of state without a
// background pressure, c = 10 U_ref), to t = 0.225 l^2/nu, against the series solution. Exit 0
// if the L2 error over the fluid particles, relative to U_ref = F l^2 / (8 nu), is at most 6e-3:
// the start-up studies' bound past the impulsive start (0.3% at 40 across, by the first-order
// factor 40/n at 20). The poiseuille-convergence study measures 2.441e-3 at 20 across and
// 0.225 s (docs/verification/startup-flows.md), and so does this program.
#include <sph/channel_fill.h>
#include <sph/simulation.h>

#include <cmath>
#include <cstdio>

namespace {

// Morris, Fox & Zhu 1997, eq. 22: the start-up from rest under the body force F.
double poiseuille_series(double y, double t, double l, double nu, double f) {
  double u = f / (2.0 * nu) * y * (l - y);
  for (int n = 1; n < 400; n += 2)
    u -= 4.0 * f * l * l / (nu * M_PI * M_PI * M_PI * n * n * n) * std::sin(n * M_PI * y / l) *
         std::exp(-n * n * M_PI * M_PI * nu * t / (l * l));
  return u;
}

}  // namespace

int main() {
  const double l = 1e-3, period = 0.6e-3, nu = 1e-6, rho0 = 1e3, f = 2e-4;
  const int across = 20;
  const double dx = l / across, u_ref = f * l * l / (8.0 * nu);

  sph::Physics physics;  // quintic spline, summation density, Morris walls, absolute equation of state
  physics.smoothing_length = dx;
  physics.sound_speed = 10.0 * u_ref;
  physics.reference_density = rho0;
  physics.body_force.x = f;
  physics.speed_limit = 10.0 * u_ref;

  sph::StraightChannel channel;
  channel.period = period;
  channel.upper_wall_y = l;
  const int wall_rows = sph::wall_rows_for_support(sph::support_factor(physics.kernel) * dx, dx);
  sph::ChannelParticles fill = sph::fill_straight_channel(channel, across, wall_rows, {rho0, nu * rho0});
  sph::Simulation simulation(fill.particles, physics, fill.domain);

  const double t = 0.225 * l * l / nu;
  simulation.advance_to(t);

  const sph::Particles& p = simulation.particles();
  double sum2 = 0.0;
  int fluid = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (p.kind[i] != sph::Kind::fluid) continue;
    const double e = p.vx[i] - poiseuille_series(p.y[i], simulation.time(), l, nu, f);
    sum2 += e * e;
    ++fluid;
  }
  const double l2 = std::sqrt(sum2 / fluid) / u_ref;
  std::printf("Poiseuille start-up, %d across, %d fluid particles, %llu steps, t = %g s: L2 / U_ref = %.3e "
              "(bound 6e-3)\n",
              across, fluid, static_cast<unsigned long long>(simulation.steps()), simulation.time(), l2);
  return l2 <= 6e-3 ? 0 : 1;
}
