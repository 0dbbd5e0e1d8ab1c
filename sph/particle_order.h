// The order the particles are kept in memory (docs/architecture.md, "The SPH core, shaped for speed"):
// in rows one particle spacing high, bottom to top, and along each row by x. On a lattice this is
// the fill's own row order, and a flow that shears along x (every channel here) keeps it: a
// particle's neighbours then lie in a few short runs of memory, and the neighbour list of each
// particle walks its neighbourhood in the same pattern as the list of the particle before.
// Ordered by the cells of the neighbour search instead (cells of the support radius, ~10
// particles each) that pattern changes from particle to particle, and the step slowed: on the
// 1216-particle channel, 1 thread, 40 000 steps, 383-414 ns per particle-step in rows against 390
// rising to 650-720 by cell, the pairs per step the same (docs/verification/cost-and-performance.md; the likely cause,
// mispredicted branches in the pair loops, could not be counted: this machine has no hardware
// counters).
#pragma once

#include <cstdint>
#include <vector>

#include "cell_list.h"

namespace sph {

class RowOrder {
 public:
  // spacing: the particle spacing (m), the height of a row and the width of a bin along it.
  RowOrder(const Domain& domain, double spacing);

  // The particle indices in row order: bins of one spacing, row-major (bottom to top, along x from
  // x_min), each bin's particles in their present order; by a counting sort, O(N), nothing
  // allocated after the first call for the same particle count.
  const std::vector<std::uint32_t>& order(const std::vector<double>& x, const std::vector<double>& y);

 private:
  std::uint32_t bin(double x, double y) const;

  Domain domain_;
  double spacing_;
  long columns_, rows_;
  std::vector<std::uint32_t> order_, bin_of_, cursor_;
};

}  // namespace sph
