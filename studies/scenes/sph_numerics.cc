#include "studies/scenes/sph_numerics.h"

#include "studies/harness/input_error.h"
#include "sph/kernels.h"

namespace studies {

void declare_sph_numerics_parameters(ParameterSet& p, const std::string& sound_speed,
                                     const std::string& sound_speed_meaning, bool zero_sound_speed_allowed) {
  p.declare_choice("kernel", "quintic_spline", "smoothing kernel", sph::kernel_type_names());
  p.declare_real("smoothing_ratio", "1.0", "", "smoothing length over particle spacing, h / dx", 0.5, true, 4.0, true);
  p.declare_choice("wall_model", "adami", "wall boundary model (docs/physics.md section 1)", sph::wall_model_names());
  p.declare_choice("density_form", "summation",
                   "continuity / density form (number_density_continuity: the number density by its rate, m_i sum_j "
                   "v_ij . grad W_ij)",
                   sph::density_form_names());
  p.declare_choice("viscosity_form", "morris", "viscous term: Morris 1997 or the thesis' strain-rate form",
                   sph::viscosity_form_names());
  p.declare_choice("equation_of_state", "relative",
                   "p = c^2 rho0 (rho / rho0 - 1) + p_b (relative) or p = c^2 rho (absolute)", sph::equation_of_state_names());
  p.declare_real_unbounded("background_pressure", "0", "Pa", "p_b of the relative equation of state");
  p.declare_real("sound_speed", sound_speed, "m/s", "artificial sound speed c: " + sound_speed_meaning, 0.0,
                 zero_sound_speed_allowed);
  p.declare_real("time_step_factor", "1", "", "time step as a fraction of the stability bound", 0.0, false, 10.0, true);
  declare_viscous_integration_parameters(p);
}

void declare_viscous_integration_parameters(ParameterSet& p) {
  p.declare_choice("viscous_integration", "explicit",
                   "time integration of the viscous term: explicit (in the kick-drift-kick step, bound by "
                   "0.125 h^2/nu), crank_nicolson or backward_euler (implicit, Morris viscosity only: the step "
                   "is no longer bound by h^2/nu; sph/implicit_viscosity.h)",
                   sph::viscous_integration_names());
  p.declare_real("implicit_viscosity_tolerance", "1e-6", "",
                 "implicit viscosity: conjugate-gradient stop, residual over the right-hand side", 0.0, false, 1e-2,
                 true);
  p.declare_choice("time_stepping", "single",
                   "single: every step evaluates every force; dual (Zhang, Hu & Adams 2017, as SPHinXsys): "
                   "acoustic sub-steps hold the viscous force of an advection step of 0.25 min(h/|v|, h^2/nu) "
                   "(sph/simulation.h; explicit viscosity only)",
                   sph::time_stepping_names());
  p.declare_flag("kernel_correction", false,
                 "Morris viscous term with the kernel-gradient correction B = (sum V x (x) grad W)^-1 (Bonet & Lok "
                 "1999): exact Laplacian of quadratic fields on any arrangement (Morris viscosity only)");
  p.declare_choice("riemann_dissipation", "none",
                   "the low-dissipation Riemann solver's dissipation (Zhang, Hu & Adams 2017; SPHinXsys): density, "
                   "an acoustic diffusion in the continuity density (density_form = continuity or "
                   "number_density_continuity, or dual time stepping's sub-steps) that damps the sound waves the "
                   "sub-steps leave undamped and the pressure noise of disordered particles (docs/verification/cost-and-performance.md); full, "
                   "also a pair pressure rho0 w min(3w, c) between approaching particles (sph/physics.h)",
                   sph::riemann_dissipation_names());
  p.declare_real("shifting_coefficient", "0", "",
                 "particle shifting once per advection step, dr = -C s h^2 sum V grad W, at most 0.1 h, the "
                 "particle taking the velocity of where it lands (0: off; not with a cell)",
                 0.0, true, 2.0, true);
  p.declare_choice("shifting_scale", "uniform",
                   "s of the particle shift: uniform, s = 1 (SPHinXsys); speed, s = 4 |v| tau / h, the fraction of "
                   "h/4 the particle travels in the advection step tau (after Skillen et al. 2013), so that a slow "
                   "flow is hardly shifted",
                   sph::shifting_scale_names());
  p.declare_real("neighbour_skin", "0.05", "",
                 "Verlet skin of the neighbour lists over the support radius: a longer list per particle, rebuilt "
                 "less often (sph/neighbour_list.h; the pair loops in SIMD lanes take the skin's entries too, and "
                 "0.05 steps the channel 1.15 times and the parachute 1.14 times faster than 0.1, "
                 "docs/verification/cost-and-performance.md)",
                 0.0, true, 1.0, true);
}

void read_sph_numerics(const ParameterSet& p, double spacing, sph::Physics& physics) {
  physics.kernel = sph::kernel_type_from_string(p.choice("kernel"));
  physics.smoothing_length = p.real("smoothing_ratio") * spacing;
  physics.density = sph::density_form_from_string(p.choice("density_form"));
  physics.viscosity = sph::viscosity_form_from_string(p.choice("viscosity_form"));
  physics.wall_model = sph::wall_model_from_string(p.choice("wall_model"));
  physics.equation_of_state = sph::equation_of_state_from_string(p.choice("equation_of_state"));
  physics.sound_speed = p.real("sound_speed");
  physics.background_pressure = p.real("background_pressure");
  physics.time_step_factor = p.real("time_step_factor");
  physics.viscous_integration = sph::viscous_integration_from_string(p.choice("viscous_integration"));
  physics.implicit_viscosity_tolerance = p.real("implicit_viscosity_tolerance");
  physics.time_stepping = sph::time_stepping_from_string(p.choice("time_stepping"));
  physics.kernel_correction = p.flag("kernel_correction");
  physics.riemann_dissipation = sph::riemann_dissipation_from_string(p.choice("riemann_dissipation"));
  physics.shifting_coefficient = p.real("shifting_coefficient");
  physics.shifting_scale = sph::shifting_scale_from_string(p.choice("shifting_scale"));
  physics.neighbour_skin = p.real("neighbour_skin");
  if (physics.time_stepping == sph::TimeStepping::dual &&
      physics.viscous_integration != sph::ViscousIntegration::explicit_step)
    throw InputError("parameter 'time_stepping' = 'dual' needs viscous_integration = explicit (viscous_integration = '" +
                     p.choice("viscous_integration") + "'); allowed with implicit viscosity: single");
  if (physics.riemann_dissipation == sph::RiemannDissipation::density &&
      !sph::is_continuity(physics.density) && physics.time_stepping != sph::TimeStepping::dual)
    throw InputError("parameter 'riemann_dissipation' = 'density' acts on the continuity density: it needs "
                     "density_form = continuity or number_density_continuity, or time_stepping = dual (density_form "
                     "= '" + p.choice("density_form") + "', time_stepping = '" + p.choice("time_stepping") + "')");
  if (physics.kernel_correction && physics.viscosity != sph::ViscosityForm::morris)
    throw InputError("parameter 'kernel_correction' = 'true' needs viscosity_form = morris (viscosity_form = '" +
                     p.choice("viscosity_form") + "'); allowed with strain_rate: false");
  if (physics.viscous_integration != sph::ViscousIntegration::explicit_step &&
      physics.viscosity != sph::ViscosityForm::morris)
    throw InputError("parameter 'viscous_integration' = '" + p.choice("viscous_integration") +
                     "' needs viscosity_form = morris (viscosity_form = '" + p.choice("viscosity_form") +
                     "'); allowed with strain_rate: explicit");
}

}  // namespace studies
