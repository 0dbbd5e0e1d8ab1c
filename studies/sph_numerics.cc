#include "sph_numerics.h"

#include "input_error.h"
#include "sph/kernels.h"

namespace studies {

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
