// Particle snapshots for ParaView (docs/architecture.md, contracts): VTK XML PolyData (.vtp, binary,
// compressed) with point arrays `velocity` (3 components), `density`, `pressure`, `kind`, `id`,
// and the snapshot's time as field data `TimeValue` (what VTK's XML readers and ParaView report as
// the time) and `TIME` (what deal.II writes); a .pvd collection per run lists the snapshots in time.
#pragma once

#include <array>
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
// A cell's membrane: its points in ring order, their velocities (m/s), the rest length l0_k of
// each edge k (point k to k + 1, the last to the first) and an id per point (the particle's, or
// the marker's index).
struct MembraneSnapshot {
  sph::Contour contour;
  std::vector<std::array<double, 2>> velocity;
  std::vector<double> rest_length;
  std::vector<long> id;
};
// The membrane as one closed polyline (VTK XML PolyData) with point data `velocity` (3
// components), `strain` (l/l0 - 1 of the two edges at the point, averaged) and `id`.
void write_membrane_snapshot(const std::string& path, const MembraneSnapshot& membrane, double time);
// Several cells' membranes in one file: one closed polyline each, in order, with the point data of
// one membrane and, with more than one, `cell` (the membrane's index) as point and cell data.
void write_membrane_snapshot(const std::string& path, const std::vector<MembraneSnapshot>& membranes, double time);

// A ParaView data collection (.pvd) of (time, file relative to the .pvd). The file is rewritten at
// every add(), so that a run stopped part-way (unstable, killed) leaves a collection of every
// snapshot it wrote.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  void add(double time, const std::string& relative_file);

 private:
  void write() const;
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace studies
