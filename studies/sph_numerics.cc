#include "sph_numerics.h"

#include "input_error.h"
#include "sph/kernels.h"

namespace studies {

void declare_sph_numerics_parameters(ParameterSet& p, const std::string& sound_speed,
                                     const std::string& sound_speed_meaning) {
  p.declare_choice("kernel", "quintic_spline", "smoothing kernel", {"cubic_spline", "quintic_spline", "wendland_c2"});
  p.declare_real("smoothing_ratio", "1.0", "", "smoothing length over particle spacing, h / dx", 0.5, true, 4.0, true);
  p.declare_choice("wall_model", "adami", "wall boundary model (physics.md section 1)", {"dummy", "morris", "adami"});
  p.declare_choice("density_form", "summation", "continuity / density form",
                   {"summation", "number_density", "normalised_summation", "continuity"});
  p.declare_choice("viscosity_form", "morris", "viscous term: Morris 1997 or the thesis' strain-rate form",
                   {"morris", "strain_rate"});
  p.declare_choice("equation_of_state", "relative",
                   "p = c^2 rho0 (rho / rho0 - 1) + p_b (relative) or p = c^2 rho (absolute)", {"relative", "absolute"});
  p.declare_real_unbounded("background_pressure", "0", "Pa", "p_b of the relative equation of state");
  p.declare_real("sound_speed", sound_speed, "m/s", "artificial sound speed c: " + sound_speed_meaning, 0.0, false);
  p.declare_real("time_step_factor", "1", "", "time step as a fraction of the stability bound", 0.0, false, 10.0, true);
  declare_viscous_integration_parameters(p);
}

void declare_viscous_integration_parameters(ParameterSet& p) {
  p.declare_choice("viscous_integration", "explicit",
                   "time integration of the viscous term: explicit (in the kick-drift-kick step, bound by "
                   "0.125 h^2/nu), crank_nicolson or backward_euler (implicit, Morris viscosity only: the step "
                   "is no longer bound by h^2/nu; sph/implicit_viscosity.h)",
                   {"explicit", "crank_nicolson", "backward_euler"});
  p.declare_real("implicit_viscosity_tolerance", "1e-6", "",
                 "implicit viscosity: conjugate-gradient stop, residual over the right-hand side", 0.0, false, 1e-2,
                 true);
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
  if (physics.viscous_integration != sph::ViscousIntegration::explicit_step &&
      physics.viscosity != sph::ViscosityForm::morris)
    throw InputError("parameter 'viscous_integration' = '" + p.choice("viscous_integration") +
                     "' needs viscosity_form = morris (viscosity_form = '" + p.choice("viscosity_form") +
                     "'); allowed with strain_rate: explicit");
}

}  // namespace studies
