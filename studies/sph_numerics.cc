#include "sph_numerics.h"

#include "sph/kernels.h"

namespace studies {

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
}

}  // namespace studies
