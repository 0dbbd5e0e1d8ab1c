#include "sparse_lu.h"

#include <suitesparse/umfpack.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace reference_fem {

namespace {

void check(int status, const char* what) {
  if (status != UMFPACK_OK)
    throw std::runtime_error(std::string("sparse LU: UMFPACK's ") + what + " failed with status " +
                             std::to_string(status) + (status == UMFPACK_WARNING_singular_matrix ? " (singular matrix)" : ""));
}

}  // namespace

SparseLu::~SparseLu() {
  free_numeric();
  free_symbolic();
}

void SparseLu::free_numeric() {
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  numeric_ = nullptr;
}

void SparseLu::free_symbolic() {
  if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

void SparseLu::factorise(const dealii::SparseMatrix<double>& A) {
  const dealii::SparsityPattern& pattern = A.get_sparsity_pattern();
  const std::int64_t n = std::int64_t(A.m());
  if (&pattern != pattern_ || row_start_.size() != std::size_t(n + 1)) {
    // The pattern, each row's columns sorted, and where each sorted entry sits in deal.II's storage.
    free_numeric();
    free_symbolic();
    pattern_ = &pattern;
    row_start_.assign(1, 0);
    column_.clear();
    from_.clear();
    std::vector<std::pair<std::int64_t, std::size_t>> row;
    std::size_t entry = 0;
    for (std::int64_t i = 0; i < n; ++i) {
      row.clear();
      for (auto it = pattern.begin(i); it != pattern.end(i); ++it, ++entry) row.emplace_back(it->column(), entry);
      std::sort(row.begin(), row.end());
      for (const auto& [j, k] : row) {
        column_.push_back(j);
        from_.push_back(k);
      }
      row_start_.push_back(std::int64_t(column_.size()));
    }
    value_.resize(column_.size());
    control_.assign(UMFPACK_CONTROL, 0.0);
    umfpack_dl_defaults(control_.data());
    control_[UMFPACK_IRSTEP] = 0;  // no iterative refinement (header)
  }
  // The values in deal.II's order are those of its iterator over the rows.
  std::vector<double> stored;
  stored.reserve(value_.size());
  for (std::int64_t i = 0; i < n; ++i)
    for (auto it = A.begin(i); it != A.end(i); ++it) stored.push_back(it->value());
  for (std::size_t k = 0; k < value_.size(); ++k) value_[k] = stored[from_[k]];
  if (!symbolic_)
    check(int(umfpack_dl_symbolic(n, n, row_start_.data(), column_.data(), value_.data(), &symbolic_, control_.data(),
                                  nullptr)),
          "symbolic analysis");
  free_numeric();
  check(int(umfpack_dl_numeric(row_start_.data(), column_.data(), value_.data(), symbolic_, &numeric_,
                               control_.data(), nullptr)),
        "numeric factorisation");
  ++factorisations_;
}

void SparseLu::solve(dealii::Vector<double>& x, const dealii::Vector<double>& b) const {
  if (!numeric_) throw std::logic_error("sparse LU: solve before factorise");
  x.reinit(b.size(), true);
  // The arrays hold A^T in compressed columns: UMFPACK_At solves (A^T)^T x = b.
  check(int(umfpack_dl_solve(UMFPACK_At, row_start_.data(), column_.data(), value_.data(), x.begin(), b.begin(),
                             numeric_, control_.data(), nullptr)),
        "solve");
}

}  // namespace reference_fem
