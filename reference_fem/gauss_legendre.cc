#include "gauss_legendre.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace reference_fem {

// The eigenvalues of the Jacobi matrix of the Legendre recursion are the points; the squared
// first components of its eigenvectors, times the integral of the weight (2), the weights.
void gauss_legendre(int n, Eigen::VectorXd& points, Eigen::VectorXd& weights) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) J(k, k - 1) = J(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(J);
  points = eigen.eigenvalues();
  weights = 2.0 * eigen.eigenvectors().row(0).transpose().array().square();
}

}  // namespace reference_fem
