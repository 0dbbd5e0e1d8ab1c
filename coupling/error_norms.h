// Error norms of a computed field against a reference (physics.md section 2, error protocol):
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

// Observed order of convergence between two resolutions n_coarse < n_fine (particles across):
// log(e_coarse / e_fine) / log(n_fine / n_coarse).
double observed_order(double error_coarse, double error_fine, double n_coarse, double n_fine);

}  // namespace coupling
