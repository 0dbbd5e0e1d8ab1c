#include "error_norms.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coupling {

ErrorNorms relative_errors(const std::vector<double>& computed, const std::vector<double>& reference,
                           double reference_velocity) {
  if (computed.size() != reference.size() || computed.empty())
    throw std::invalid_argument("relative_errors: the two fields must be non-empty and of one size");
  if (!(reference_velocity > 0.0))
    throw std::invalid_argument("relative_errors: the reference velocity must be > 0");
  double sum2 = 0.0, max_abs = 0.0;
  for (std::size_t i = 0; i < computed.size(); ++i) {
    const double e = computed[i] - reference[i];
    sum2 += e * e;
    max_abs = std::max(max_abs, std::abs(e));
  }
  return {std::sqrt(sum2 / double(computed.size())) / reference_velocity, max_abs / reference_velocity};
}

double observed_order(double error_coarse, double error_fine, double n_coarse, double n_fine) {
  return std::log(error_coarse / error_fine) / std::log(n_fine / n_coarse);
}

}  // namespace coupling
