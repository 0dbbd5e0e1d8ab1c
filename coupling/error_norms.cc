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

ErrorNorms relative_vector_errors(const std::vector<double>& u, const std::vector<double>& v,
                                  const std::vector<double>& u_reference, const std::vector<double>& v_reference,
                                  const std::vector<double>& weights, double reference_velocity) {
  const std::size_t n = u.size();
  if (n == 0 || v.size() != n || u_reference.size() != n || v_reference.size() != n || weights.size() != n)
    throw std::invalid_argument("relative_vector_errors: the fields and weights must be non-empty and of one size");
  if (!(reference_velocity > 0.0))
    throw std::invalid_argument("relative_vector_errors: the reference velocity must be > 0");
  double sum2 = 0.0, sum_w = 0.0, max_abs = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(weights[i] > 0.0)) throw std::invalid_argument("relative_vector_errors: every weight must be > 0");
    const double e2 = (u[i] - u_reference[i]) * (u[i] - u_reference[i]) + (v[i] - v_reference[i]) * (v[i] - v_reference[i]);
    sum2 += weights[i] * e2;
    sum_w += weights[i];
    max_abs = std::max(max_abs, std::sqrt(e2));
  }
  return {std::sqrt(sum2 / sum_w) / reference_velocity, max_abs / reference_velocity};
}

double observed_order(double error_coarse, double error_fine, double n_coarse, double n_fine) {
  return std::log(error_coarse / error_fine) / std::log(n_fine / n_coarse);
}

}  // namespace coupling
