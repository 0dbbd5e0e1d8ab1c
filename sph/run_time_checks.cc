// The run-time checks of the SPH core (docs/architecture.md, exit code 3): every fluid particle
// finite, inside the domain and between its wall lines, below the speed limit and near its rest
// density after every step; with a cell, every membrane_check_interval steps, a membrane that does
// not cross itself and no particle on the wrong side of it.
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph {

// One fluid particle's run-time checks: lowers the first failing index of the check it fails.
void Simulation::scan_stability(std::size_t i, std::size_t& first_nonfinite, std::size_t& first_outside,
                                std::size_t& first_fast, std::size_t& first_dense) const {
  const Particles& p = particles_;
  const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  if (!(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(v2) && std::isfinite(p.rho[i])))
    first_nonfinite = std::min(first_nonfinite, i);
  else if (!domain_.periodic_y &&
           (p.y[i] < domain_.y_min || p.y[i] > domain_.y_max ||
            (domain_.has_wall_lines() && domain_.walls.behind_wall(p.x[i], p.y[i]) > domain_.wall_tolerance)))
    first_outside = std::min(first_outside, i);
  else if (v2 > physics_.speed_limit * physics_.speed_limit)
    first_fast = std::min(first_fast, i);
  else if (std::abs(p.rho[i] / p.rho0[i] - 1.0) > physics_.density_deviation_limit)
    first_dense = std::min(first_dense, i);
}

// Run-time checks (docs/architecture.md, exit code 3): every fluid particle finite, inside the
// domain and not behind a wall line (Domain::walls, wall_tolerance), slower than the speed limit
// and within the density deviation limit. A failure names the check of the root cause first: a non-finite value
// before a particle out of the domain or through a wall, before a speed, before a density (a
// particle gone wrong disturbs the densities of its neighbours, which may come earlier in the
// arrays). An explicit step's last kick scans in its own sweep (scan_stability); other steps scan
// here.
void Simulation::check_stability() const {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  std::size_t first_nonfinite = n, first_outside = n, first_fast = n, first_dense = n;
  if (stability_scanned_) {
    first_nonfinite = stability_scan_.first_nonfinite;
    first_outside = stability_scan_.first_outside;
    first_fast = stability_scan_.first_fast;
    first_dense = stability_scan_.first_dense;
  } else {
#pragma omp parallel for schedule(static) reduction(min : first_nonfinite, first_outside, first_fast, first_dense)
    for (std::size_t i = 0; i < n; ++i)
      if (!is_wall(p.kind[i])) scan_stability(i, first_nonfinite, first_outside, first_fast, first_dense);
  }
  if (first_nonfinite == n && first_outside == n && first_fast == n && first_dense == n) return;
  std::ostringstream check;
  std::size_t i = n;
  if (first_nonfinite < n) {
    i = first_nonfinite;
    check << "non-finite value (position, velocity or density)";
  } else if (first_outside < n) {
    i = first_outside;
    if (p.y[i] < domain_.y_min || p.y[i] > domain_.y_max)
      check << "particle outside the domain (through a wall)";
    else
      check << "particle through a wall: " << domain_.walls.behind_wall(p.x[i], p.y[i])
            << " m behind the wall line (allowed: " << domain_.wall_tolerance << " m)";
  } else if (first_fast < n) {
    i = first_fast;
    check << "speed " << std::hypot(p.vx[i], p.vy[i]) << " m/s above the limit " << physics_.speed_limit << " m/s";
  } else {
    i = first_dense;
    check << "density " << p.rho[i] << " kg/m^3 deviates from its phase's rest density " << p.rho0[i]
          << " by more than " << 100.0 * physics_.density_deviation_limit << "%";
  }
  std::ostringstream where;
  where << " at t = " << time_ << " s (step " << steps_ << "), particle id " << p.id[i] << " at (x, y) = ("
        << p.x[i] << ", " << p.y[i] << ") m";
  throw InstabilityError("unstable: " + check.str() + where.str());
}

// The membrane checks (docs/physics.md section 3; exit code 3): no ring may cross itself and no
// particle may be on the wrong side of a membrane (plasma or another cell inside a cell, a cell's
// cytoplasm outside it).
void Simulation::check_membrane() const {
  std::ostringstream where;
  where << " at t = " << time_ << " s (step " << steps_ << ")";
  const auto of_cell = [&](std::size_t c) {
    return membranes_.size() > 1 ? " of cell " + std::to_string(c) : std::string();
  };
  for (std::size_t c = 0; c < membranes_.size(); ++c) {
    const Contour contour = membrane_contour(c);
    const std::vector<std::uint32_t>& ring = rings_[c];
    std::size_t a = 0, b = 0;
    if (contour.self_intersects(&a, &b)) {
      std::ostringstream message;
      message << "unstable: the membrane" << of_cell(c) << " crosses itself (edges from ring positions " << a
              << " and " << b << ", near (x, y) = (" << particles_.x[ring[a]] << ", " << particles_.y[ring[a]]
              << ") m)" << where.str();
      throw InstabilityError(message.str());
    }
    const LeakCount leaks = leaked_particles(particles_, contour, domain_, static_cast<std::int32_t>(c));
    if (leaks.count > 0) {
      std::ostringstream message;
      message << "unstable: " << leaks.count << " particle(s) leaked through the membrane" << of_cell(c);
      if (leaks.of_other_cells > 0) message << " (" << leaks.of_other_cells << " of other cells: the cells overlap)";
      message << ", the first id " << leaks.first_id << " at (x, y) = (" << leaks.first_x << ", " << leaks.first_y
              << ") m" << where.str();
      throw InstabilityError(message.str());
    }
  }
}

}  // namespace sph
