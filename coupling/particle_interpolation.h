// SPH fields at arbitrary points (docs/physics.md section 5, "Comparison protocol"): kernel
// interpolation of the particles' values, Shepard-normalised or first-order corrected by moving
// least squares, so that a profile across a channel or a mesh point reads the particles without
// binning. The particles come as positions and volumes V_j = m_j / rho_j; any number of fields is
// read through the same weights:
//
//   f(p) = sum_j w_j(p) f_j,
//   Shepard:  w_j = V_j W(|p - x_j|) / sum_k V_k W(|p - x_k|)          (reproduces constants)
//   MLS:      w_j = V_j W_j P(0)^T M^-1 P(x_j - p),  P(d) = (1, d_x, d_y),
//             M = sum_k V_k W_k P(x_k - p) P(x_k - p)^T                 (reproduces linear fields)
//
// (Belytschko et al. 1996; Bonet & Lok 1999 for the corrected SPH form.) Near a wall the fluid
// particles lie on one side of the point; the MLS weights extrapolate linearly there, the
// Shepard ones are biased by the one-sided support.
#pragma once

#include <cstdint>
#include <vector>

#include "sph/cell_list.h"
#include "sph/kernels.h"
#include "sph/particles.h"

namespace coupling {

enum class InterpolationMethod { shepard, moving_least_squares };

// The weights of one point: f(p) = sum_k weight[k] f[particle[k]].
struct InterpolationStencil {
  std::vector<std::uint32_t> particle;
  std::vector<double> weight;
  // What was used: MLS falls back to Shepard where its moment matrix is singular (fewer than
  // three particles, or all on a line); empty when no particle is within the support.
  InterpolationMethod method = InterpolationMethod::shepard;
  bool empty() const { return particle.empty(); }
  double apply(const std::vector<double>& field) const;
};

class ParticleInterpolator {
 public:
  // Positions wrapped into the domain's period, volumes > 0. Throws std::invalid_argument for
  // arrays of different sizes, no particles, or a non-positive smoothing length.
  ParticleInterpolator(const sph::Domain& domain, sph::KernelType kernel, double smoothing_length,
                       std::vector<double> x, std::vector<double> y, std::vector<double> volume);

  // The particles that are not walls (fluid, membrane, cytoplasm) of a run, V = m / rho.
  static ParticleInterpolator of_fluid(const sph::Particles& particles, const sph::Domain& domain,
                                       sph::KernelType kernel, double smoothing_length);
  // A field of the same particles, in the order of_fluid took them (vx, say).
  static std::vector<double> fluid_values(const sph::Particles& particles, const std::vector<double>& field);

  InterpolationStencil stencil(double px, double py, InterpolationMethod method) const;
  std::size_t size() const { return x_.size(); }

 private:
  double kernel_value(double r) const;

  sph::Domain domain_;
  sph::KernelType kernel_;
  double h_;
  std::vector<double> x_, y_, volume_;
  sph::CellList cells_;
};

}  // namespace coupling
