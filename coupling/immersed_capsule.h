// A capsule in Stokes flow by the finite-element immersed boundary method (Boffi,
// Gastaldi, Heltai & Peskin 2008, "On the hyper-elastic formulation of the immersed boundary
// method"; deal.II step-60/step-70's codimension-one coupling): the mesh-based reference for cell
// shapes. A closed membrane of N markers X_k, with the membrane laws of the SPH cell
// (sph/membrane.h: springs, worm-like chain, bending, perimeter penalty), in a straight periodic
// channel between no-slip walls, driven by a body force rho F along x, viscosity mu_out outside
// the membrane and mu_in = lambda mu_out inside:
//
//   -div(2 mu e(u)) + grad p = rho F e_x + sum_k G_k delta(x - X_k),   div u = 0,   (1)
//   dX_k/dt = u(X_k),                                                             (2)
//
// e(u) = (grad u + grad u^T) / 2 the strain rate (with one viscosity, -div(2 mu e(u)) = -mu lap u
// for a solenoidal u).
// G_k = -dE/dX_k the membrane force on marker k (N/m per unit depth). In the weak form of (1)
// the forces enter as int_Gamma g . v_h ds along the polygon through the markers (g the force per
// unit length, linear along each edge, its integral sum_k G_k; Gauss points on each edge): the
// finite-element functions themselves spread the forces and interpolate the velocity back, so the
// FE immersed boundary method needs no discrete delta. Q2 velocity and discontinuous P1 pressure:
// each cell conserves mass, which keeps the capsule from leaking (2.6x less than Taylor-Hood
// Q2/Q1 on the same mesh; tests/coupling/test_immersed_capsule.cc); with one viscosity the
// Stokes operator is factorised once (UMFPACK, reference_fem/sparse_lu.h). (2) is Heun's method
// (second order) with a time step below the explicit bound of the membrane's stiffest mode, found
// from the FE mobility of a marker (the velocity one unit point force gives at its own point on
// this mesh).
//
// A viscosity contrast (lambda != 1; the indicator function of front tracking, Unverdi &
// Tryggvason 1992) takes mu at each quadrature point from the membrane's position, mu = mu_out +
// (mu_in - mu_out) H(d), d the signed distance to the polygon (> 0 inside) and H a smoothed
// Heaviside over a band of half width eps = `viscosity_band` mesh cells (H = (1 + d/eps +
// sin(pi d/eps)/pi) / 2 for |d| < eps). The matrix then
// changes as the cell moves: it is rebuilt at each solve (the constant outer part copied, the
// contrast added on the cells near the membrane) and solved by GMRES preconditioned with the
// factorisation of an earlier matrix, refactorised when GMRES needs more than a few iterations.
//
// The fluid is incompressible, so the enclosed area is kept by the flow itself, to the
// discretisation's weak divergence; the SPH cell's area penalty (a remedy for SPH's
// compressibility) would only add a stiff mode here and is refused.
//
// The header holds no deal.II; the solver lives in immersed_capsule.cc (serial).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "sph/contour.h"
#include "sph/membrane.h"

namespace coupling {

struct CapsuleParameters {
  // The straight channel: y_min <= y <= y_min + width, periodic in 0 <= x < period.
  double period = 0.0, width = 0.0, y_min = 0.0;
  double viscosity = 1.2e-3;          // mu_out, Pa s (the plasma's)
  double viscosity_ratio = 1.0;       // lambda = mu_in / mu_out (the cytoplasm's over the plasma's)
  double viscosity_band = 1.0;        // half width of the smoothed viscosity jump, in mesh cells
  double body_force_density = 0.0;    // rho F along x, N/m^3
  sph::MembraneLaws laws;             // area_modulus and repulsion must be 0 (above)
  sph::Contour rest;                  // rest shape, counterclockwise; its edges give l0 and theta0
  sph::Contour initial;               // the markers at t = 0 (as many as `rest`); empty: `rest`
  int degree = 2;                     // velocity Q(degree), pressure P(degree - 1) discontinuous
  int cells_across = 32;              // square cells: cells_across across the width
  double time_step_factor = 0.5;      // of the explicit bound 2 / (k_eff M) of Heun's method
  // Gauss points per membrane edge that spread the force along it (0: point forces at the
  // markers; immersed_capsule.cc, solve).
  int spreading_points = 3;

  // Throws std::invalid_argument naming the parameter, its value and what is allowed: fewer than
  // 3 markers, a clockwise rest shape, a marker outside the channel, mu <= 0, an area modulus or
  // repulsion, a time-step factor outside (0, 1], a viscosity ratio <= 0, a band outside [0.5, 4].
  void check() const;
};

class ImmersedCapsule {
 public:
  explicit ImmersedCapsule(const CapsuleParameters& parameters);
  ~ImmersedCapsule();

  // Advances to time t (s): Heun steps of the chosen size, the last one landing on t.
  void advance_to(double t);

  double time() const;
  long steps() const;
  double time_step() const;
  // The markers, x continued across the periodic seam (the contour stays unwrapped).
  const sph::Contour& contour() const;
  // The FE velocity at the markers at the current positions (m/s), and its mean: the capsule's
  // velocity.
  std::vector<std::array<double, 2>> marker_velocities() const;
  std::array<double, 2> mean_velocity() const;
  // The FE velocity at points (x wrapped into the period), with the membrane's forces at the
  // current positions.
  std::vector<std::array<double, 2>> velocity_at(const std::vector<std::array<double, 2>>& points) const;
  unsigned long unknowns() const;
  // The LU factorisations made (1 without a contrast) and the GMRES iterations taken (0 without).
  long factorisations() const;
  long krylov_iterations() const;

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace coupling
