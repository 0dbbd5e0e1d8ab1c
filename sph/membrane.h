// The cell membrane (docs/physics.md section 3; thesis section 2.2.4): a closed ring of membrane
// particles that are SPH particles too (Hosseini & Feng 2009) and carry, besides the fluid forces,
// the forces of the membrane laws, each optional and each the gradient of an energy per unit depth
// (J/m) of the ring x_0 .. x_{N-1}, edges e_k = x_{k+1} - x_k:
//
//   linear springs (thesis eq. 2.5)  F = k (l - l0) along each edge     E = k/2 sum (l_k - l0_k)^2
//   worm-like chain (Marko-Siggia, Fedosov 2010)  F = k_wlc [f(l/l_max) - f(l0/l_max)],
//                                   f(x) = 1/(4 (1 - x)^2) - 1/4 + x, stress-free at l0, with
//                                   k_wlc such that dF/dl = k at l0, diverging at l_max
//   worm-like chain with a power law (Fedosov 2010's WLC-POW)  F = k_wlc [f(l/l_max) -
//                                   f(l0/l_max) (l0/l)^2], the same but diverging at l -> 0 too:
//                                   an edge resists collapse as it resists stretch
//   bending                          E_b = kb/2 sum (theta_k - theta0_k)^2 / l0_k (turning angles)
//   area penalty                     E_A = kA (A - A0)^2 / (2 A0)
//   perimeter penalty                E_L = kL (L - L0)^2 / (2 L0)
//
// and the short-range repulsion between any two particles of a scene with a cell but ring
// neighbours (against leakage, self-crossing and particles meeting; Monaghan 1994's boundary
// force, thesis eq. 3.53): F_ij = D [(r0/r)^12 - (r0/r)^4] x_ij / r^2 for r < r0 (two fluid
// particles: r0 / 2 in its place), evaluated in the momentum pass.
// Per unit depth: k in N/m^2 (k l0 is the 2D elastic modulus E_s, N/m), kb in J, kA in N/m^2
// (a 2D bulk modulus: the pressure jump per relative area change), kL in N/m, D in J/m.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cell_list.h"
#include "contour.h"
#include "particles.h"

namespace sph {

enum class SpringLaw { none, linear, worm_like_chain, worm_like_chain_power };
std::string to_string(SpringLaw);
SpringLaw spring_law_from_string(const std::string&);  // throws std::invalid_argument
std::vector<std::string> spring_law_names();           // every law's name, in the parameter files' order

struct MembraneLaws {
  SpringLaw spring = SpringLaw::linear;
  double spring_constant = 0.0;       // k, N/m^2
  double wlc_max_stretch = 2.2;       // l_max / l0 of the worm-like chain (> 1)
  double bending_modulus = 0.0;       // kb, J
  bool bending_from_rest_shape = true;  // theta0 from the rest shape; else 0 (a circle is stress-free)
  double area_modulus = 0.0;          // kA, N/m^2
  double perimeter_modulus = 0.0;     // kL, N/m
  double repulsion_strength = 0.0;    // D, J/m (0: off)
  double repulsion_range = 0.0;       // r0, m
};

// The ring's rest state, taken from the positions the particles start at.
struct Membrane {
  MembraneLaws laws;
  std::vector<double> rest_length;  // l0_k of edge k (ring position k to k + 1)
  std::vector<double> rest_angle;   // theta0_k, turning angle at ring position k (rad)
  double rest_area = 0.0, rest_perimeter = 0.0;
  std::size_t size() const { return rest_length.size(); }
  bool empty() const { return rest_length.empty(); }
};

// The rest state of the ring through `contour` (counterclockwise, unwrapped). Throws
// std::invalid_argument for fewer than 3 vertices or a clockwise contour.
Membrane make_membrane(const Contour& contour, const MembraneLaws& laws);

// The particle index of every ring position of cell `cell`'s membrane, from Particles::ring and
// Particles::cell; throws std::invalid_argument unless positions 0 .. expected_size - 1 appear
// exactly once.
void ring_particles(const Particles& particles, std::size_t expected_size, std::vector<std::uint32_t>& index,
                    std::int32_t cell = 0);

// The membrane as a contour: ring positions in order, unwrapped across the periodic seam by
// minimum-image edges from ring position 0.
Contour membrane_contour(const Particles& particles, const std::vector<std::uint32_t>& ring_index,
                         const Domain& domain);

// Leaked particles (docs/physics.md section 3) of cell `cell`, whose membrane is the contour: plasma
// (Kind::fluid) inside the contour, the cell's cytoplasm outside it, and another cell's cytoplasm
// or membrane inside it (cells that overlap), each particle tested at its periodic image nearest
// the contour.
struct LeakCount {
  std::size_t count = 0;
  std::size_t of_other_cells = 0;  // of them, the particles of other cells (the cells overlap)
  std::int64_t first_id = -1;      // of the first leaked particle found, -1 if none
  double first_x = 0.0, first_y = 0.0;
};
LeakCount leaked_particles(const Particles& particles, const Contour& membrane, const Domain& domain,
                           std::int32_t cell = 0);

// Adds the membrane-law forces, divided by the particle masses, to ax, ay of the ring particles.
// Returns an upper estimate of the ring's stiffness (N/m^2): the largest eigenvalue of the
// energy's Hessian over the laws, for the time-step bound 0.25 sqrt(m / k_eff).
double add_membrane_forces(Particles& particles, const std::vector<std::uint32_t>& ring_index,
                           const Membrane& membrane, const Domain& domain);

// The total membrane energy per unit depth (J/m) at the current positions (for tests and
// diagnostics; the forces are its negative gradient).
double membrane_energy(const Particles& particles, const std::vector<std::uint32_t>& ring_index,
                       const Membrane& membrane, const Domain& domain);

// How far the ring is from its rest state, whatever laws it carries (docs/physics.md section 3,
// "Diagnostics"): the largest edge strain max_k (l_k / l0_k - 1), and the bending measure
// B = 1/2 sum_k (theta_k - theta0_k)^2 / lambda_k (1/m; lambda_k the mean rest length of the two
// edges at k), so that the bending energy is kb B.
struct MembraneDeformation {
  double max_strain = 0.0;
  double bending_measure = 0.0;
};
MembraneDeformation membrane_deformation(const Particles& particles, const std::vector<std::uint32_t>& ring_index,
                                         const Membrane& membrane, const Domain& domain);

}  // namespace sph
