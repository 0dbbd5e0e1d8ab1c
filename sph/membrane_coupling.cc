// The membrane in the SPH step (docs/physics.md section 3): the membrane laws' forces on the ring
// particles after the fluid forces (membrane.h), and the ring as a contour.
#include "simulation.h"

#include <algorithm>
#include <cmath>

namespace sph {

// The membrane laws (membrane.h) on the ring particles, after the fluid forces; their stiffness
// bounds the next time step.
void Simulation::membrane_pass() {
  membrane_stiffness_ = add_membrane_forces(particles_, ring_, membrane_, domain_);
  double max_a2 = 0.0;
  for (std::uint32_t i : ring_)
    max_a2 = std::max(max_a2, particles_.ax[i] * particles_.ax[i] + particles_.ay[i] * particles_.ay[i]);
  max_acceleration_ = std::max(max_acceleration_, std::sqrt(max_a2));
}

Contour Simulation::membrane_contour() const {
  return has_cell() ? sph::membrane_contour(particles_, ring_, domain_) : Contour{};
}

}  // namespace sph
