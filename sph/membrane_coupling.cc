// The membrane in the SPH step (docs/physics.md section 3): the membrane laws' forces on the ring
// particles after the fluid forces (membrane.h), and the ring as a contour.
#include "simulation.h"

#include <algorithm>
#include <cmath>

namespace sph {

// The membrane laws (membrane.h) on every cell's ring particles, after the fluid forces; the
// stiffest ring bounds the next time step.
void Simulation::membrane_pass() {
  membrane_stiffness_ = 0.0;
  double max_a2 = 0.0;
  for (std::size_t c = 0; c < membranes_.size(); ++c) {
    membrane_stiffness_ = std::max(membrane_stiffness_, add_membrane_forces(particles_, rings_[c], membranes_[c], domain_));
    for (std::uint32_t i : rings_[c])
      max_a2 = std::max(max_a2, particles_.ax[i] * particles_.ax[i] + particles_.ay[i] * particles_.ay[i]);
  }
  max_acceleration_ = std::max(max_acceleration_, std::sqrt(max_a2));
}

void Simulation::find_rings() {
  rings_.resize(membranes_.size());
  for (std::size_t c = 0; c < membranes_.size(); ++c)
    ring_particles(particles_, membranes_[c].size(), rings_[c], static_cast<std::int32_t>(c));
}

Contour Simulation::membrane_contour(std::size_t cell) const {
  return has_cell() ? sph::membrane_contour(particles_, rings_.at(cell), domain_) : Contour{};
}

}  // namespace sph
