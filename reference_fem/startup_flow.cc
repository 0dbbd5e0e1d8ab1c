#include "startup_flow.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace reference_fem {

namespace {

constexpr double series_tolerance = 1e-14;  // relative to U_ref

void check(const PlateFlowParameters& parameters) {
  if (!(parameters.gap > 0.0) || !(parameters.kinematic_viscosity > 0.0)) {
    std::ostringstream message;
    message << "startup flow needs gap > 0 and kinematic_viscosity > 0; got gap = " << parameters.gap
            << " m, kinematic_viscosity = " << parameters.kinematic_viscosity << " m^2/s";
    throw std::invalid_argument(message.str());
  }
}

// Smallest N such that amplitude_bound(N) exp(-decay N^2 t) < tolerance for all terms from N on
// (both the amplitude bound and the exponential fall with N).
template <class Bound>
long terms_needed(Bound amplitude_bound, double decay_rate, double t) {
  long n = 1;
  while (amplitude_bound(n) * std::exp(-decay_rate * double(n) * double(n) * t) >= series_tolerance) {
    if (n > 100000000L) throw std::runtime_error("startup series: too many terms (t too small)");
    n = n < 64 ? n + 1 : n + n / 8;
  }
  return n;
}

// u at every height, from the pointwise series.
template <class Series>
std::vector<double> profile(const Series& series, const std::vector<double>& y, double t) {
  std::vector<double> u(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) u[i] = series.velocity(y[i], t);
  return u;
}

}  // namespace

CouetteSeries::CouetteSeries(const PlateFlowParameters& parameters, double wall_velocity)
    : parameters_(parameters), wall_velocity_(wall_velocity) {
  check(parameters);
}

long CouetteSeries::terms(double t) const {
  if (t <= 0.0) return 0;
  const double l = parameters_.gap, nu = parameters_.kinematic_viscosity;
  // |term n| / U_ref <= 2 / (n pi) exp(-nu n^2 pi^2 t / l^2)
  return terms_needed([](long n) { return 2.0 / (M_PI * double(n)); }, nu * M_PI * M_PI / (l * l), t);
}

double CouetteSeries::velocity(double y, double t) const {
  const double l = parameters_.gap, nu = parameters_.kinematic_viscosity, v0 = wall_velocity_;
  if (t <= 0.0) return y >= l ? v0 : 0.0;  // at rest; the plate moves from t = 0
  const long n_max = terms(t);
  double u = v0 * y / l;
  for (long n = 1; n <= n_max; ++n) {
    const double k = double(n) * M_PI / l;
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    u += 2.0 * v0 / (double(n) * M_PI) * sign * std::sin(k * y) * std::exp(-nu * k * k * t);
  }
  return u;
}

std::vector<double> CouetteSeries::velocity(const std::vector<double>& y, double t) const {
  return profile(*this, y, t);
}

std::string CouetteSeries::description() const {
  return "startup Couette flow, series solution (Morris, Fox & Zhu 1997, section 4.1)";
}

PoiseuilleSeries::PoiseuilleSeries(const PlateFlowParameters& parameters, double body_force)
    : parameters_(parameters), body_force_(body_force) {
  check(parameters);
}

double PoiseuilleSeries::reference_velocity() const {
  const double l = parameters_.gap;
  return body_force_ * l * l / (8.0 * parameters_.kinematic_viscosity);
}

long PoiseuilleSeries::terms(double t) const {
  if (t <= 0.0) return 0;
  const double l = parameters_.gap, nu = parameters_.kinematic_viscosity;
  // term m = 2n+1: |term| / U_max <= 32 / (pi^3 m^3) exp(-m^2 pi^2 nu t / l^2); count m = 1, 2, ...
  // (an upper bound over odd m), then convert to the index n.
  const long m = terms_needed([](long k) { return 32.0 / (std::pow(M_PI, 3) * std::pow(double(k), 3)); },
                              nu * M_PI * M_PI / (l * l), t);
  return m / 2 + 1;
}

double PoiseuilleSeries::velocity(double y, double t) const {
  const double l = parameters_.gap, nu = parameters_.kinematic_viscosity, F = body_force_;
  if (t <= 0.0) return 0.0;
  double u = F / (2.0 * nu) * y * (l - y);
  const long n_max = terms(t);
  for (long n = 0; n <= n_max; ++n) {
    const double m = 2.0 * double(n) + 1.0;
    const double k = m * M_PI / l;
    u -= 4.0 * F * l * l / (nu * std::pow(M_PI, 3) * m * m * m) * std::sin(k * y) * std::exp(-nu * k * k * t);
  }
  return u;
}

std::vector<double> PoiseuilleSeries::velocity(const std::vector<double>& y, double t) const {
  return profile(*this, y, t);
}

std::string PoiseuilleSeries::description() const {
  return "startup Poiseuille flow, series solution (Morris, Fox & Zhu 1997, section 4.2)";
}

}  // namespace reference_fem
