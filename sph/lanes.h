// SIMD lanes over a particle's neighbours (docs/verification/cost-and-performance.md, "The cost of a
// pair"): the pair loops take the entries of a particle's list eight at a time, gather the
// neighbours' fields into the lanes of one vector and do the pair's arithmetic on all eight at once.
// std::experimental::simd maps the eight lanes onto the build's instruction set (one AVX-512
// register, two AVX2 ones, four SSE ones).
#pragma once

#include <cstdint>
#include <experimental/simd>

namespace sph {

namespace stdx = std::experimental;
constexpr int lane_count = 8;
// Whether the pair loops run in lanes: where the instruction set holds four doubles or more in one
// register (AVX2, AVX-512). With two (SSE) the gathers and selects cost more than the lanes save,
// and the loops stay scalar.
constexpr bool pair_loops_in_lanes = stdx::native_simd<double>::size() >= 4;
// Whether the SPH core, as built (RBC_SPH_MARCH), runs its pair loops in lanes: a code built for
// another instruction set than the core's, such as a test, asks the core rather than
// pair_loops_in_lanes.
bool core_pair_loops_in_lanes();
using Lanes = stdx::fixed_size_simd<double, lane_count>;
using LaneMask = Lanes::mask_type;

// The list indices of one block of lanes.
using LaneIndices = std::uint32_t[lane_count];

// a[j] of each lane's neighbour j.
[[gnu::always_inline]] inline Lanes gather(const double* a, const LaneIndices& j) {
  return Lanes([&](auto l) { return a[j[l]]; });
}

// The square root of each lane. GCC 12's AVX-512 square root starts from an undefined register,
// which -Wmaybe-uninitialized takes for a read of one (GCC bug 105593): silenced here alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
[[gnu::always_inline]] inline Lanes square_root(const Lanes& x) { return stdx::sqrt(x); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace sph
