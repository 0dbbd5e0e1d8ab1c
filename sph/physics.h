// The physics of one run, chosen once (docs/architecture.md): every option of docs/physics.md section 1 is
// a field here, and Simulation instantiates its step loop for the kernel, viscosity form and wall
// model chosen, so that a run pays nothing for the options it does not use.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "kernels.h"

namespace sph {

// Continuity / density (docs/physics.md section 1).
enum class DensityForm {
  summation,             // thesis eq. 3.42: rho_i = sum_j m_j W_ij
  number_density,        // Hu & Adams 2006: rho_i = m_i sum_j W_ij
  normalised_summation,  // thesis eq. 3.43: sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij
  continuity,            // thesis eq. 3.45: d rho_i / dt = sum_j m_j v_ij . grad_i W_ij
  number_density_continuity  // the number density by its rate: d rho_i / dt = m_i sum_j v_ij . grad_i W_ij
};

// A density form integrated in time (a continuity equation), which carries the Riemann dissipation.
inline bool is_continuity(DensityForm f) {
  return f == DensityForm::continuity || f == DensityForm::number_density_continuity;
}

enum class ViscosityForm {
  morris,      // Morris, Fox & Zhu 1997
  strain_rate  // thesis eq. 3.48-3.50 (Liu & Liu): divergence of mu times the strain rate
};

enum class WallModel {
  dummy,   // wall particles take part in the sums as they are (thesis' coupled boundary)
  morris,  // Morris 1997: wall velocity extrapolated through the wall line for the viscous term
  adami    // Adami, Hu & Adams 2012: pressure and velocity extrapolated from the fluid
};

enum class EquationOfState {
  absolute,  // p = c^2 rho (thesis eq. 3.51, Morris 1997)
  relative   // p = c^2 (rho - rho0) + p_b
};

// How the viscous term is integrated in time. Explicit: in the kick-drift-kick step, which then
// obeys the viscous bound 0.125 h^2 / nu. Implicit (Morris viscosity only): each kick takes the
// viscous term by a theta scheme on the SPH viscous operator, with the other accelerations as a
// source, solved by conjugate gradients (implicit_viscosity.h), so that the step is no longer
// bound by h^2 / nu. Crank-Nicolson (theta = 1/2, after four backward-Euler half steps) is second
// order in time; backward Euler (theta = 1) first order but damps every mode (L-stable).
enum class ViscousIntegration { explicit_step, crank_nicolson, backward_euler };

// How the step is organised in time. Single: every step evaluates every force (kick-drift-kick).
// Dual (Zhang, Hu & Adams 2017, as SPHinXsys does): acoustic sub-steps, bound by 0.25 h/c, advance
// pressure, body force and membrane forces, while the viscous force, the density by its form
// (summation: a reinitialisation) and the particle regularity (kernel correction, shifting) are
// evaluated once per advection step, 0.25 min(h / |v|_max, h^2 / nu_max), and held in between
// (the sub-steps' density follows the continuity equation).
enum class TimeStepping { single, dual };

// The dissipation of the low-dissipation Riemann solver (Zhang, Hu & Adams 2017; SPHinXsys's
// acoustic steps). none; density: the continuity density's acoustic diffusion, the solver's
// velocity jump, rho_i / c sum_j V_j (p_i - p_j) W'_ij / rho0_ij over the fluid neighbours, linear
// in the pressure difference: it damps the sound waves that dual time stepping's held viscous
// force pumps; full: also the pair pressure of approaching particles raised by 1/2 rho0 w min(3 w, c)
// (w = -v_ij . x_ij / r > 0; their star pressure, as SPHinXsys), which a shear flow feels too
// (docs/physics.md section 1, density).
enum class RiemannDissipation { none, density, full };

// How strongly particle shifting acts on each particle (docs/physics.md section 1, particle
// shifting). uniform: the whole shift every advection step (SPHinXsys's transport-velocity
// correction); speed: scaled by 4 |v_i| tau / h, the fraction of the advection bound's h / 4 that
// the particle travels in the advection step tau (after Skillen et al. 2013's shifting diffusion
// D = A h |v| dt), so that a slow flow, which the viscous bound steps, is hardly shifted.
enum class ShiftingScale { uniform, speed };

// The viscosity a pair of particles of two phases shares (Hu & Adams 2006).
enum class InterfaceViscosity {
  arithmetic,  // (mu_i + mu_j) / 2
  harmonic     // 2 mu_i mu_j / (mu_i + mu_j): the continuity of shear stress across the interface
};

std::string to_string(DensityForm);
std::string to_string(ViscosityForm);
std::string to_string(WallModel);
std::string to_string(EquationOfState);
std::string to_string(InterfaceViscosity);
std::string to_string(ViscousIntegration);  // explicit, crank_nicolson, backward_euler
std::string to_string(TimeStepping);        // single, dual
std::string to_string(RiemannDissipation);  // none, density, full
std::string to_string(ShiftingScale);       // uniform, speed
// Each throws std::invalid_argument whose message lists the allowed names.
DensityForm density_form_from_string(const std::string&);
ViscosityForm viscosity_form_from_string(const std::string&);
WallModel wall_model_from_string(const std::string&);
EquationOfState equation_of_state_from_string(const std::string&);
InterfaceViscosity interface_viscosity_from_string(const std::string&);
ViscousIntegration viscous_integration_from_string(const std::string&);
TimeStepping time_stepping_from_string(const std::string&);
RiemannDissipation riemann_dissipation_from_string(const std::string&);
ShiftingScale shifting_scale_from_string(const std::string&);
// The names of every value of each choice, in the order the parameter files list them.
std::vector<std::string> density_form_names();
std::vector<std::string> viscosity_form_names();
std::vector<std::string> wall_model_names();
std::vector<std::string> equation_of_state_names();
std::vector<std::string> interface_viscosity_names();
std::vector<std::string> viscous_integration_names();
std::vector<std::string> time_stepping_names();
std::vector<std::string> riemann_dissipation_names();
std::vector<std::string> shifting_scale_names();

// F(t) = F0 (1 + amplitude sin(angular_frequency t)), m/s^2, on every particle but the walls.
struct BodyForce {
  double x = 0.0, y = 0.0;
  double amplitude = 0.0;
  double angular_frequency = 0.0;
  // false: the acceleration F on every particle, whatever its phase (gravity-like; the thesis).
  // true: F is a pressure gradient per reference density, a force rho0 F per unit volume, so that
  // a particle of rest density rho0_i feels rho0 F / rho0_i (the same driving for every phase).
  bool per_unit_volume = false;

  double factor(double t) const {
    return amplitude == 0.0 ? 1.0 : 1.0 + amplitude * std::sin(angular_frequency * t);
  }
  double magnitude_bound() const { return std::hypot(x, y) * (1.0 + std::abs(amplitude)); }
};

struct Physics {
  KernelType kernel = KernelType::quintic_spline;
  double smoothing_length = 0.0;  // h, m
  DensityForm density = DensityForm::summation;
  ViscosityForm viscosity = ViscosityForm::morris;
  WallModel wall_model = WallModel::morris;
  EquationOfState equation_of_state = EquationOfState::absolute;

  double sound_speed = 0.0;          // c, m/s
  double reference_density = 0.0;    // rho0, kg/m^3
  double background_pressure = 0.0;  // p_b, relative equation of state only, Pa
  // eta^2 / h^2 in the Morris viscous term's denominator (r^2 + eta^2). Morris 1997 used 0.01;
  // on a lattice that scales the viscous term by a constant 0.99 (quintic), an error that no
  // resolution removes (docs/verification/startup-flows.md). It only guards r -> 0.
  double viscous_regularisation = 1e-4;
  // Bound on the Morris extrapolation factor beta = min(beta_max, 1 + d_B / d_A). Morris 1997 used
  // 1.5, which cuts the linear extrapolation short for every wall row but the first and lets the
  // wall slip by O(dx); 10 keeps it exact for fluid particles at least dx/2 from the wall line.
  double morris_beta_max = 10.0;
  double xsph_epsilon = 0.0;  // XSPH off when 0
  // Kernel-gradient correction of the Morris viscous term (Bonet & Lok 1999): the pair's
  // x_ij . grad W_ij becomes x_ij . B grad W_ij, B_i = (sum_j V_j x_ji (x) grad_i W_ij)^-1, the
  // pair's mean (B_i + B_j) / 2 (a wall neighbour: B_i). On a lattice the plain sum misses the
  // Laplacian by a kernel- and h-dependent constant (3.6% short for Wendland C2 at h = 1.3 dx,
  // 0.07% long for the quintic spline at h = dx), which B removes; on other arrangements it rescales
  // each pair by the neighbourhood's second moment. B is computed once per advection step.
  bool kernel_correction = false;
  // Particle shifting against the clustering a shear flow leaves (Xu et al. 2009, Lind et al.
  // 2012; SPHinXsys's transport-velocity correction): once per advection step every fluid particle
  // moves by dr_i = -shifting_coefficient s_i h^2 sum_j V_j grad_i W_ij (walls included), at most
  // 0.1 h, toward a uniform arrangement, s_i by shifting_scale; 0: off. Its velocity becomes that
  // of where it lands (Lind et al. 2012). Not with a cell (the membrane's sides must stay).
  double shifting_coefficient = 0.0;
  ShiftingScale shifting_scale = ShiftingScale::uniform;
  // In every continuity density (density) and also every pressure force (full) of the run.
  RiemannDissipation riemann_dissipation = RiemannDissipation::none;
  TimeStepping time_stepping = TimeStepping::single;
  // Implicit viscosity: the integration, and the conjugate-gradient stop, |residual| <=
  // tolerance |right-hand side| (the right-hand side is the velocity increment's, so the
  // tolerance is relative to the change a sub-step makes) within max_iterations.
  ViscousIntegration viscous_integration = ViscousIntegration::explicit_step;
  double implicit_viscosity_tolerance = 1e-6;
  int implicit_viscosity_max_iterations = 1000;
  BodyForce body_force;
  // Scenes with a cell (several phases and a membrane): the pair viscosity of the Hu & Adams 2006
  // momentum equation, and how often (in steps) the membrane is checked for leaked particles and
  // self-crossing (exit code 3).
  InterfaceViscosity interface_viscosity = InterfaceViscosity::harmonic;
  int membrane_check_interval = 20;

  // Time step: dt = time_step_factor * (the smallest bound of TimeStepBounds); a forced time step
  // (> 0) is used as it is, and is refused if it exceeds the bound.
  double time_step_factor = 1.0;
  // The membrane's bound 0.5 sqrt(m / k_eff) times this, at most 4 (kick-drift-kick's limit
  // omega dt < 2 on an undamped spring). Above 1 only with implicit viscosity, whose damping of the
  // membrane's fastest modes in the same kick keeps the step stable (docs/verification/cost-and-performance.md).
  double membrane_time_step_factor = 1.0;
  double forced_time_step = 0.0;

  // Run-time stability checks (exit code 3 in the driver): the largest allowed speed (m/s) and
  // relative density deviation |rho / rho0 - 1| of any fluid particle.
  double speed_limit = 0.0;  // 0: 0.5 * sound_speed
  double density_deviation_limit = 0.1;

  // Neighbour search: the Verlet skin as a fraction of the support radius, and the number of
  // searches between reorders of the particles into rows (RowOrder: memory locality; 0 never).
  double neighbour_skin = 0.05;
  int reorder_interval = 4;

  // How the loops over the particles are split over the threads: in ranges sized by the threads'
  // measured speeds (work_partition.h), or equal ranges (OpenMP's schedule(static)). The results
  // are the same bits either way.
  bool measured_thread_split = true;
};

// Morris 1997 time-step bounds (docs/physics.md section 1), each in s; and the membrane's,
// 0.5 sqrt(m / k_eff) with k_eff the largest stiffness of its laws (a quarter of the limit
// omega dt < 2 of kick-drift-kick on a spring), infinite without a membrane.
struct TimeStepBounds {
  double acoustic;      // 0.25 h / c
  double viscous;       // 0.125 h^2 / nu_max (infinite with implicit viscosity)
  double acceleration;  // 0.25 sqrt(h / |a|_max)
  double membrane = std::numeric_limits<double>::infinity();
  double smallest() const { return std::min(std::min(acoustic, viscous), std::min(acceleration, membrane)); }
};

TimeStepBounds time_step_bounds(double smoothing_length, double sound_speed,
                                double max_kinematic_viscosity, double max_acceleration,
                                double membrane_mass = 0.0, double membrane_stiffness = 0.0);

}  // namespace sph
