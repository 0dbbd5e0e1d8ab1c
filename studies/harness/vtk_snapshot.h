// Particle snapshots for ParaView (docs/architecture.md, contracts): VTK XML PolyData (.vtp, binary,
// compressed) with point arrays `velocity` (3 components), `density`, `pressure`, `kind`, `id`
// and field data `TIME`; a .pvd collection per run lists the snapshots in time.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sph/contour.h"
#include "sph/particles.h"

namespace studies {

// A per-particle array written beside the standard ones (a comparison's reference field and its
// error, say): `components` values per particle, in the particles' order.
struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

void write_particle_snapshot(const std::string& path, const sph::Particles& particles, double time,
                             const std::vector<PointArray>& extra = {});
// A cell's membrane as one closed polyline (VTK XML PolyData), field data `TIME`.
void write_contour_snapshot(const std::string& path, const sph::Contour& contour, double time);

// A ParaView data collection: (time, file relative to the .pvd).
class PvdCollection {
 public:
  void add(double time, const std::string& relative_file) { entries_.emplace_back(time, relative_file); }
  void write(const std::string& path) const;

 private:
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace studies
