// Error norms of a computed field against a reference (docs/physics.md section 2, error protocol):
// L2 = sqrt(mean (u - u_ref)^2) / U_ref and Linf = max |u - u_ref| / U_ref.
#pragma once

#include <vector>

namespace coupling {

struct ErrorNorms {
  double l2 = 0.0;
  double linf = 0.0;
};

// Throws std::invalid_argument if the sizes differ, the sets are empty or U_ref <= 0.
ErrorNorms relative_errors(const std::vector<double>& computed, const std::vector<double>& reference,
                           double reference_velocity);

// A velocity field against a reference, weighted by volumes or quadrature weights w > 0 (the
// comparisons of SPH with the meshes, docs/physics.md section 5): L2 = sqrt(sum w |e|^2 / sum w) /
// U_ref, Linf = max |e| / U_ref, e the vector difference (u - u_ref, v - v_ref). Throws
// std::invalid_argument if the sizes differ, the sets are empty, a weight is not positive or
// U_ref <= 0.
ErrorNorms relative_vector_errors(const std::vector<double>& u, const std::vector<double>& v,
                                  const std::vector<double>& u_reference, const std::vector<double>& v_reference,
                                  const std::vector<double>& weights, double reference_velocity);

// Observed order of convergence between two resolutions n_coarse < n_fine (particles across):
// log(e_coarse / e_fine) / log(n_fine / n_coarse).
double observed_order(double error_coarse, double error_fine, double n_coarse, double n_fine);

}  // namespace coupling
