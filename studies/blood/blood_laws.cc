#include "studies/blood/blood_laws.h"

#include <cmath>

namespace studies {

double pries_1992_relative_viscosity(double d, double h) {
  const double mu_045 = 220.0 * std::exp(-1.3 * d) + 3.2 - 2.44 * std::exp(-0.06 * std::pow(d, 0.645));
  const double s = 1.0 / (1.0 + 1e-11 * std::pow(d, 12.0));
  const double c = (0.8 + std::exp(-0.075 * d)) * (-1.0 + s) + s;
  return 1.0 + (mu_045 - 1.0) * (std::pow(1.0 - h, c) - 1.0) / (std::pow(1.0 - 0.45, c) - 1.0);
}

double pries_1990_tube_over_discharge(double d, double h) {
  return h + (1.0 - h) * (1.0 + 1.7 * std::exp(-0.415 * d) - 0.6 * std::exp(-0.011 * d));
}

}  // namespace studies
