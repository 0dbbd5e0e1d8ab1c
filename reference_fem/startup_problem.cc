#include "startup_problem.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace reference_fem {

double PulsatileSignal::value(double t) const {
  if (t <= 0.0) return 0.0;
  return mean * (1.0 + pulsation * std::sin(angular_frequency * t));
}

double PulsatileSignal::derivative(double t) const {
  if (t <= 0.0) return 0.0;
  return mean * pulsation * angular_frequency * std::cos(angular_frequency * t);
}

StartupProblem StartupProblem::couette(double gap, double density, double kinematic_viscosity,
                                       double wall_velocity) {
  StartupProblem problem;
  problem.layers = {{gap, density, density * kinematic_viscosity}};
  problem.upper_wall_velocity.mean = wall_velocity;
  problem.check();
  return problem;
}

StartupProblem StartupProblem::poiseuille(double gap, double density, double kinematic_viscosity,
                                          double body_force) {
  StartupProblem problem;
  problem.layers = {{gap, density, density * kinematic_viscosity}};
  problem.body_force.mean = body_force;
  problem.check();
  return problem;
}

double StartupProblem::gap() const {
  double l = 0.0;
  for (const FluidLayer& layer : layers) l += layer.thickness;
  return l;
}

double StartupProblem::viscous_time() const {
  double nu_max = 0.0;
  for (const FluidLayer& layer : layers) nu_max = std::max(nu_max, layer.dynamic_viscosity / layer.density);
  return gap() * gap() / nu_max;
}

void StartupProblem::check() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (layers.empty()) fail("startup problem: no fluid layer");
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const FluidLayer& layer = layers[k];
    std::ostringstream where;
    where << "startup problem, layer " << k << ": ";
    if (!(layer.thickness > 0.0) || !std::isfinite(layer.thickness))
      fail(where.str() + "thickness must be > 0 m, got " + std::to_string(layer.thickness));
    if (!(layer.density > 0.0) || !std::isfinite(layer.density))
      fail(where.str() + "density must be > 0 kg/m^3, got " + std::to_string(layer.density));
    if (!(layer.dynamic_viscosity > 0.0) || !std::isfinite(layer.dynamic_viscosity))
      fail(where.str() + "dynamic viscosity must be > 0 Pa s, got " + std::to_string(layer.dynamic_viscosity));
  }
  for (const PulsatileSignal* signal : {&body_force, &lower_wall_velocity, &upper_wall_velocity})
    if (!std::isfinite(signal->mean) || !std::isfinite(signal->pulsation) ||
        !std::isfinite(signal->angular_frequency) || signal->angular_frequency < 0.0)
      fail("startup problem: driving must be finite with angular frequency >= 0");
}

double StartupProblem::reference_velocity() const {
  StartupProblem steady = *this;
  steady.body_force.pulsation = steady.lower_wall_velocity.pulsation = steady.upper_wall_velocity.pulsation = 0.0;
  return TimePeriodicSolution(steady).steady_maximum();
}

std::string StartupProblem::description() const {
  std::ostringstream text;
  text << layers.size() << (layers.size() == 1 ? " fluid layer" : " fluid layers") << " between plates "
       << gap() << " m apart; F = " << body_force.mean << " m/s^2";
  if (!body_force.is_constant())
    text << " (1 + " << body_force.pulsation << " sin(" << body_force.angular_frequency << " t))";
  text << ", upper plate " << upper_wall_velocity.mean << " m/s";
  if (!upper_wall_velocity.is_constant())
    text << " (1 + " << upper_wall_velocity.pulsation << " sin(" << upper_wall_velocity.angular_frequency
         << " t))";
  if (lower_wall_velocity.mean != 0.0) text << ", lower plate " << lower_wall_velocity.mean << " m/s";
  return text.str();
}

TimePeriodicSolution::TimePeriodicSolution(const StartupProblem& problem) {
  problem.check();
  const std::size_t K = problem.layers.size();
  layers_.resize(K);
  double y = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    const FluidLayer& layer = problem.layers[k];
    layers_[k].y0 = y;
    layers_[k].y1 = y + layer.thickness;
    // mu u_s'' = -rho F: the quadratic coefficient of the steady flow in this layer.
    layers_[k].quadratic = -layer.density * problem.body_force.mean / (2.0 * layer.dynamic_viscosity);
    y += layer.thickness;
  }

  // Steady flow: unknowns (s_k, o_k); wall values, and continuity of u and mu u' at interfaces.
  {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * K, 2 * K);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * K);
    std::size_t row = 0;
    A(row, 1) = 1.0;  // o_0 = v_lower
    b(row++) = problem.lower_wall_velocity.mean;
    for (std::size_t k = 0; k < K; ++k) {
      const double t = problem.layers[k].thickness, q = layers_[k].quadratic;
      const double mu = problem.layers[k].dynamic_viscosity;
      if (k + 1 < K) {
        const double mu_next = problem.layers[k + 1].dynamic_viscosity;
        A(row, 2 * k) = t, A(row, 2 * k + 1) = 1.0, A(row, 2 * k + 3) = -1.0;  // u continuous
        b(row++) = -q * t * t;
        A(row, 2 * k) = mu, A(row, 2 * k + 2) = -mu_next;                      // mu u' continuous
        b(row++) = -2.0 * mu * q * t;
      } else {
        A(row, 2 * k) = t, A(row, 2 * k + 1) = 1.0;  // u(l) = v_upper
        b(row++) = problem.upper_wall_velocity.mean - q * t * t;
      }
    }
    const Eigen::VectorXd x = A.partialPivLu().solve(b);
    for (std::size_t k = 0; k < K; ++k) layers_[k].slope = x(2 * k), layers_[k].offset = x(2 * k + 1);
  }

  // Periodic response: amplitudes of Im[. exp(i omega t)] for F, v_lower, v_upper.
  double omega = 0.0;
  for (const PulsatileSignal* signal :
       {&problem.body_force, &problem.lower_wall_velocity, &problem.upper_wall_velocity}) {
    if (signal->is_constant() || signal->mean == 0.0) continue;
    if (omega != 0.0 && signal->angular_frequency != omega)
      throw std::invalid_argument(
          "time-periodic solution: the body force and the plates must pulsate at one angular frequency");
    omega = signal->angular_frequency;
  }
  angular_frequency_ = omega;
  if (omega == 0.0) return;
  using complex = std::complex<double>;
  const complex i_omega(0.0, omega);
  auto amplitude = [](const PulsatileSignal& s) { return s.is_constant() ? 0.0 : s.mean * s.pulsation; };
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(2 * K, 2 * K);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(2 * K);
  for (std::size_t k = 0; k < K; ++k) {
    const FluidLayer& layer = problem.layers[k];
    layers_[k].kappa = std::sqrt(i_omega * layer.density / layer.dynamic_viscosity);
    layers_[k].particular = amplitude(problem.body_force) / i_omega;  // i omega A_p = F_hat
  }
  std::size_t row = 0;
  {  // A(0) = v_lower_hat
    const LayerCoefficients& c = layers_[0];
    const complex e = std::exp(-c.kappa * (c.y1 - c.y0));
    A(row, 0) = e, A(row, 1) = 1.0;
    b(row++) = amplitude(problem.lower_wall_velocity) - c.particular;
  }
  for (std::size_t k = 0; k < K; ++k) {
    const LayerCoefficients& c = layers_[k];
    const complex e = std::exp(-c.kappa * (c.y1 - c.y0));
    const double mu = problem.layers[k].dynamic_viscosity;
    if (k + 1 < K) {
      const LayerCoefficients& n = layers_[k + 1];
      const complex e_next = std::exp(-n.kappa * (n.y1 - n.y0));
      const double mu_next = problem.layers[k + 1].dynamic_viscosity;
      // A continuous at y1: P + C+ + C- e  =  P' + C+' e' + C-'
      A(row, 2 * k) = 1.0, A(row, 2 * k + 1) = e, A(row, 2 * k + 2) = -e_next, A(row, 2 * k + 3) = -1.0;
      b(row++) = n.particular - c.particular;
      // mu A' continuous: mu kappa (C+ - C- e) = mu' kappa' (C+' e' - C-')
      A(row, 2 * k) = mu * c.kappa, A(row, 2 * k + 1) = -mu * c.kappa * e;
      A(row, 2 * k + 2) = -mu_next * n.kappa * e_next, A(row, 2 * k + 3) = mu_next * n.kappa;
      b(row++) = 0.0;
    } else {  // A(l) = v_upper_hat
      A(row, 2 * k) = 1.0, A(row, 2 * k + 1) = e;
      b(row++) = amplitude(problem.upper_wall_velocity) - c.particular;
    }
  }
  const Eigen::VectorXcd x = A.partialPivLu().solve(b);
  for (std::size_t k = 0; k < K; ++k) layers_[k].plus = x(2 * k), layers_[k].minus = x(2 * k + 1);
}

const TimePeriodicSolution::LayerCoefficients& TimePeriodicSolution::layer_at(double y) const {
  for (const LayerCoefficients& layer : layers_)
    if (y <= layer.y1) return layer;
  return layers_.back();
}

double TimePeriodicSolution::steady_velocity(double y) const {
  const LayerCoefficients& c = layer_at(y);
  const double s = y - c.y0;
  return c.quadratic * s * s + c.slope * s + c.offset;
}

double TimePeriodicSolution::steady_maximum() const {
  // u_s is quadratic in each layer: its extremes are at the layer's edges or at its vertex.
  double u_max = 0.0;
  for (const LayerCoefficients& c : layers_) {
    std::vector<double> candidates = {c.y0, c.y1};
    if (c.quadratic != 0.0) {
      const double vertex = c.y0 - c.slope / (2.0 * c.quadratic);
      if (vertex > c.y0 && vertex < c.y1) candidates.push_back(vertex);
    }
    for (double y : candidates) u_max = std::max(u_max, std::abs(steady_velocity(y)));
  }
  return u_max;
}

double TimePeriodicSolution::velocity(double y, double t) const {
  double u = steady_velocity(y);
  if (angular_frequency_ == 0.0) return u;
  const LayerCoefficients& c = layer_at(y);
  const std::complex<double> A =
      c.particular + c.plus * std::exp(c.kappa * (y - c.y1)) + c.minus * std::exp(-c.kappa * (y - c.y0));
  return u + std::imag(A * std::exp(std::complex<double>(0.0, angular_frequency_ * t)));
}

}  // namespace reference_fem
