#include "velocity_profile.h"

#include <array>
#include <sstream>
#include <stdexcept>

#include "reference_fem/gauss_legendre.h"

namespace coupling {

double VelocityProfile::flow_rate() const {
  double q = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) q += weight[k] * u[k];
  return q;
}

VelocityProfile section_points(const ChannelGeometry& channel, double x, int n) {
  if (n < 1) throw std::invalid_argument("a profile needs at least one point");
  Eigen::VectorXd xi, w;
  reference_fem::gauss_legendre(n, xi, w);
  const double lower = channel.lower_wall(x), upper = channel.upper_wall(x), half = 0.5 * (upper - lower);
  VelocityProfile profile;
  profile.x = x;
  for (int k = 0; k < n; ++k) {
    profile.y.push_back(lower + half * (1.0 + xi(k)));
    profile.weight.push_back(half * w(k));
  }
  profile.u.assign(n, 0.0);
  profile.v.assign(n, 0.0);
  return profile;
}

VelocityProfile evaluate_profile(VelocityProfile profile,
                                 const std::function<std::array<double, 2>(double, double)>& velocity) {
  for (std::size_t k = 0; k < profile.y.size(); ++k) {
    const std::array<double, 2> uv = velocity(profile.x, profile.y[k]);
    profile.u[k] = uv[0];
    profile.v[k] = uv[1];
  }
  return profile;
}

VelocityProfile interpolate_profile(VelocityProfile profile, const ParticleInterpolator& particles,
                                    const std::vector<double>& u, const std::vector<double>& v,
                                    InterpolationMethod method) {
  for (std::size_t k = 0; k < profile.y.size(); ++k) {
    const InterpolationStencil s = particles.stencil(profile.x, profile.y[k], method);
    if (s.empty()) {
      std::ostringstream m;
      m << "no particle within the kernel support of the profile point (" << profile.x << ", " << profile.y[k]
        << ") m";
      throw std::runtime_error(m.str());
    }
    profile.u[k] = s.apply(u);
    profile.v[k] = s.apply(v);
  }
  return profile;
}

}  // namespace coupling
