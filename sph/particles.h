// The particle state as a structure of arrays (docs/architecture.md, "The SPH core, shaped for speed").
// Every per-particle quantity is one contiguous array; a particle is an index. Particles are
// put back in row order from time to time (RowOrder), so `id` is what identifies a particle across snapshots.
#pragma once

#include <cstdint>
#include <vector>

namespace sph {

// The VTK `kind` array carries these values (docs/architecture.md, contracts).
enum class Kind : std::uint8_t { fluid = 0, wall = 1, membrane = 2, cytoplasm = 3 };

struct Particles {
  // Position (m), velocity (m/s), acceleration (m/s^2).
  std::vector<double> x, y, vx, vy, ax, ay;
  // Density (kg/m^3, 2D mass per area), its rate (continuity form; the normalised summation keeps
  // its new densities there until all are summed), pressure (Pa per unit depth:
  // N/m^2 with the 2D mass per unit depth), mass per unit depth (kg/m), dynamic viscosity (Pa s).
  std::vector<double> rho, drho, p, m, mu;
  // Rest density of the particle's phase (kg/m^3): what its equation of state and density check
  // refer to when phases of different density meet (plasma, cytoplasm, membrane).
  std::vector<double> rho0;
  // XSPH velocity correction (Monaghan 1989, thesis eq. 3.52), m/s.
  std::vector<double> xsph_vx, xsph_vy;
  // Wall particles: the wall's own velocity is vx, vy. wall_nx, wall_ny is the unit normal of the
  // wall line pointing into the fluid, wall_depth the distance of the particle behind the wall
  // line (m, > 0): what the Morris 1997 extrapolation needs for walls of any shape.
  std::vector<double> wall_nx, wall_ny, wall_depth;
  // Wall particles, Adami 2012 model: the velocity used in the viscous term (2 v_wall - v~).
  std::vector<double> ghost_vx, ghost_vy;
  // Strain-rate viscosity form: the deviatoric strain rate (1/s), xx, xy, yy.
  std::vector<double> strain_xx, strain_xy, strain_yy;
  // Dual time stepping: the viscous acceleration of the last advection step, held over its
  // acoustic sub-steps (m/s^2; zero with single time stepping).
  std::vector<double> prior_ax, prior_ay;
  // Particle shifting: the displacement the next drift adds (m), computed once per advection step,
  // and the velocity change that goes with it, (grad v) dr (m/s).
  std::vector<double> shift_x, shift_y, shift_vx, shift_vy;
  // Kernel-gradient correction: the symmetric matrix B (xx, xy, yy), computed once per advection
  // step; the identity when the correction is off.
  std::vector<double> correction_xx, correction_xy, correction_yy;
  std::vector<Kind> kind;
  std::vector<std::int64_t> id;
  // Membrane particles: the position on their cell's membrane ring (0 .. N-1, counterclockwise);
  // -1 for every other particle.
  std::vector<std::int32_t> ring;
  // Membrane and cytoplasm particles: the cell they belong to (0, 1, ...; a scene of one cell has
  // only cell 0); -1 for plasma and walls.
  std::vector<std::int32_t> cell;

  std::size_t size() const { return x.size(); }

  // Appends a particle at rest with the wall fields zeroed, its rest density `density`, no ring
  // position, and cell 0 if it is membrane or cytoplasm (-1 otherwise); returns its index.
  std::size_t add(Kind kind, double x, double y, double mass, double density, double viscosity);
  // Reorders every array so that new index k holds the particle that was at order[k]. The scratch
  // arrays keep their capacity between calls, so a reorder inside the time loop allocates nothing.
  struct Scratch {
    std::vector<double> real;
    std::vector<Kind> kind;
    std::vector<std::int64_t> id;
    std::vector<std::int32_t> int32;  // ring and cell
  };
  void permute(const std::vector<std::uint32_t>& order, Scratch& scratch);
  std::size_t count(Kind kind) const;
};

inline bool is_wall(Kind k) { return k == Kind::wall; }

}  // namespace sph
