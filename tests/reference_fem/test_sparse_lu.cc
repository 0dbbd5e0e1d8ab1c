// The sparse LU of reference_fem/sparse_lu.h: it solves a nonsymmetric system to rounding, solves
// again after its values change on the same pattern (the analysis kept), and refuses to solve
// before a factorisation.
#include <gtest/gtest.h>

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <stdexcept>

#include "reference_fem/sparse_lu.h"

namespace {

// A tridiagonal, nonsymmetric, diagonally dominant matrix with a corner entry (a periodic wrap).
void fill(dealii::SparseMatrix<double>& A, double diagonal) {
  const unsigned int n = A.m();
  for (unsigned int i = 0; i < n; ++i) {
    A.set(i, i, diagonal + 0.01 * i);
    if (i > 0) A.set(i, i - 1, -1.0);
    if (i + 1 < n) A.set(i, i + 1, -0.5);
  }
  A.set(0, n - 1, -0.25);
}

double solve_error(const reference_fem::SparseLu& lu, const dealii::SparseMatrix<double>& A) {
  dealii::Vector<double> exact(A.m()), b(A.m()), x;
  for (unsigned int i = 0; i < A.m(); ++i) exact(i) = std::sin(0.3 * i) + 2.0;
  A.vmult(b, exact);
  lu.solve(x, b);
  x -= exact;
  return x.linfty_norm() / exact.linfty_norm();
}

TEST(SparseLu, SolvesAndRefactorisesOnTheSamePattern) {
  const unsigned int n = 60;
  dealii::SparsityPattern pattern(n, n, 3);
  for (unsigned int i = 0; i < n; ++i) {
    pattern.add(i, i);
    if (i > 0) pattern.add(i, i - 1);
    if (i + 1 < n) pattern.add(i, i + 1);
  }
  pattern.add(0, n - 1);
  pattern.compress();
  dealii::SparseMatrix<double> A(pattern);
  fill(A, 2.5);
  reference_fem::SparseLu lu;
  lu.factorise(A);
  EXPECT_LT(solve_error(lu, A), 1e-13);
  fill(A, 4.0);  // new values: the old factors no longer solve it
  EXPECT_GT(solve_error(lu, A), 1e-3);
  lu.factorise(A);
  EXPECT_LT(solve_error(lu, A), 1e-13);
  EXPECT_EQ(lu.factorisations(), 2);
}

TEST(SparseLu, RefusesToSolveBeforeAFactorisation) {
  const reference_fem::SparseLu lu;
  dealii::Vector<double> x, b(3);
  EXPECT_THROW(lu.solve(x, b), std::logic_error);
}

}  // namespace
