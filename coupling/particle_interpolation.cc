#include "particle_interpolation.h"

#include <Eigen/Dense>
#include <stdexcept>

namespace coupling {

double InterpolationStencil::apply(const std::vector<double>& field) const {
  double f = 0.0;
  for (std::size_t k = 0; k < particle.size(); ++k) f += weight[k] * field[particle[k]];
  return f;
}

namespace {
sph::CellList make_cells(const sph::Domain& domain, sph::KernelType kernel, double h, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<double>& volume) {
  if (!(h > 0.0)) throw std::invalid_argument("interpolation: the smoothing length must be > 0");
  if (x.empty() || x.size() != y.size() || x.size() != volume.size())
    throw std::invalid_argument("interpolation: positions and volumes must be non-empty and of one size");
  sph::CellList cells(domain, sph::support_factor(kernel) * h);
  cells.build(x, y);
  return cells;
}
}  // namespace

ParticleInterpolator::ParticleInterpolator(const sph::Domain& domain, sph::KernelType kernel, double smoothing_length,
                                           std::vector<double> x, std::vector<double> y, std::vector<double> volume)
    : domain_(domain),
      kernel_(kernel),
      h_(smoothing_length),
      x_(std::move(x)),
      y_(std::move(y)),
      volume_(std::move(volume)),
      cells_(make_cells(domain_, kernel_, h_, x_, y_, volume_)) {}

ParticleInterpolator ParticleInterpolator::of_fluid(const sph::Particles& p, const sph::Domain& domain,
                                                    sph::KernelType kernel, double smoothing_length) {
  std::vector<double> x, y, volume;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sph::is_wall(p.kind[i])) continue;
    x.push_back(p.x[i]);
    y.push_back(p.y[i]);
    volume.push_back(p.m[i] / p.rho[i]);
  }
  return ParticleInterpolator(domain, kernel, smoothing_length, std::move(x), std::move(y), std::move(volume));
}

std::vector<double> ParticleInterpolator::fluid_values(const sph::Particles& p, const std::vector<double>& field) {
  std::vector<double> values;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!sph::is_wall(p.kind[i])) values.push_back(field[i]);
  return values;
}

double ParticleInterpolator::kernel_value(double r) const {
  return sph::with_kernel(kernel_, h_, [r](const auto& kernel) { return kernel.value(r); });
}

InterpolationStencil ParticleInterpolator::stencil(double px, double py, InterpolationMethod method) const {
  InterpolationStencil s;
  std::vector<double> dx, dy;  // x_j - p, in units of h (the moment matrix stays of order one)
  cells_.for_each_near(px, py, x_, y_, [&](std::uint32_t j, double ex, double ey, double r2) {
    const double w = volume_[j] * kernel_value(std::sqrt(r2));
    if (w <= 0.0) return;
    s.particle.push_back(j);
    s.weight.push_back(w);
    dx.push_back(-ex / h_);
    dy.push_back(-ey / h_);
  });
  if (s.empty()) return s;

  if (method == InterpolationMethod::moving_least_squares && s.particle.size() >= 3) {
    // M = sum_k V_k W_k P_k P_k^T; the weights are V_j W_j (M^-1 e_0) . P_j.
    Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < s.particle.size(); ++k) {
      const Eigen::Vector3d basis(1.0, dx[k], dy[k]);
      moments += s.weight[k] * basis * basis.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moments, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d lambda = eigen.eigenvalues();  // increasing
    if (lambda(0) > 1e-10 * lambda(2)) {
      const Eigen::Vector3d c = moments.ldlt().solve(Eigen::Vector3d::UnitX());
      for (std::size_t k = 0; k < s.particle.size(); ++k) s.weight[k] *= c(0) + c(1) * dx[k] + c(2) * dy[k];
      s.method = InterpolationMethod::moving_least_squares;
      return s;
    }
  }
  // Shepard: w_j = V_j W_j / sum_k V_k W_k.
  double sum = 0.0;
  for (double w : s.weight) sum += w;
  for (double& w : s.weight) w /= sum;
  s.method = InterpolationMethod::shepard;
  return s;
}

}  // namespace coupling
