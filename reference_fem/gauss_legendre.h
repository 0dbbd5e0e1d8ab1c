// Gauss-Legendre quadrature (Golub & Welsch 1969): the n-point rule on [-1, 1], exact for
// polynomials of degree 2n - 1. Read by the spectral elements of the SUNDIALS startup flows and by
// the velocity profiles across a channel (coupling/velocity_profile), whose flow rate it integrates.
#pragma once

#include <Eigen/Core>

namespace reference_fem {

// Points in increasing order and their weights; n >= 1.
void gauss_legendre(int n, Eigen::VectorXd& points, Eigen::VectorXd& weights);

}  // namespace reference_fem
