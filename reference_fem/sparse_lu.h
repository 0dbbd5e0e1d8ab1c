// A sparse LU factorisation (UMFPACK, Davis 2004) of a deal.II matrix whose sparsity pattern stays
// fixed while its values change: the symbolic analysis (fill-reducing ordering) is done once, each
// factorise() redoes the numeric factorisation only, and solve() applies the factors without
// UMFPACK's iterative refinement (which doubles to triples the cost of a solve): the factors as a
// preconditioner or as a direct solve of a well-conditioned system. deal.II's SparseDirectUMFPACK
// does the analysis at every factorisation and refines every solve.
#pragma once

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <cstdint>
#include <vector>

namespace reference_fem {

class SparseLu {
 public:
  SparseLu() = default;
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;
  ~SparseLu();

  // Factorises A (square); the first call, or one with another pattern, also analyses it.
  void factorise(const dealii::SparseMatrix<double>& A);
  // x = A^{-1} b for the A last factorised.
  void solve(dealii::Vector<double>& x, const dealii::Vector<double>& b) const;
  // The preconditioner interface of deal.II's solvers: dst = A^{-1} src.
  void vmult(dealii::Vector<double>& dst, const dealii::Vector<double>& src) const { solve(dst, src); }

  long factorisations() const { return factorisations_; }

 private:
  void free_numeric();
  void free_symbolic();
  const dealii::SparsityPattern* pattern_ = nullptr;
  // A in compressed sparse rows with each row's columns ascending (deal.II keeps the diagonal
  // first); handed to UMFPACK as the compressed columns of A^T, and solved transposed.
  std::vector<std::int64_t> row_start_, column_;
  std::vector<std::size_t> from_;  // the entry of deal.II's storage each value comes from
  std::vector<double> value_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  std::vector<double> control_;
  long factorisations_ = 0;
};

}  // namespace reference_fem
