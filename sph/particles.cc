#include "particles.h"

#include <algorithm>

namespace sph {

namespace {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& buffer) {
  buffer.resize(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) buffer[k] = a[order[k]];
  a.swap(buffer);
}

// Applies f to every per-particle array of one element type.
template <class F>
void for_each_double_array(Particles& p, F&& f) {
  for (auto* a : {&p.x, &p.y, &p.vx, &p.vy, &p.ax, &p.ay, &p.rho, &p.drho, &p.p, &p.m, &p.mu, &p.rho0,
                  &p.xsph_vx, &p.xsph_vy, &p.wall_nx, &p.wall_ny, &p.wall_depth, &p.ghost_vx,
                  &p.ghost_vy, &p.strain_xx, &p.strain_xy, &p.strain_yy, &p.prior_ax, &p.prior_ay, &p.shift_x, &p.shift_y, &p.shift_vx, &p.shift_vy,
                  &p.correction_xx, &p.correction_xy, &p.correction_yy})
    f(*a);
}
}  // namespace

std::size_t Particles::add(Kind k, double px, double py, double mass, double density,
                           double viscosity) {
  const std::size_t index = size();
  for_each_double_array(*this, [](std::vector<double>& a) { a.push_back(0.0); });
  x[index] = px;
  y[index] = py;
  m[index] = mass;
  rho[index] = density;
  rho0[index] = density;
  mu[index] = viscosity;
  correction_xx[index] = correction_yy[index] = 1.0;
  kind.push_back(k);
  id.push_back(static_cast<std::int64_t>(index));
  ring.push_back(-1);
  cell.push_back(k == Kind::membrane || k == Kind::cytoplasm ? 0 : -1);
  return index;
}

void Particles::permute(const std::vector<std::uint32_t>& order, Scratch& scratch) {
  for_each_double_array(*this, [&](std::vector<double>& a) { permute_array(a, order, scratch.real); });
  permute_array(kind, order, scratch.kind);
  permute_array(id, order, scratch.id);
  permute_array(ring, order, scratch.int32);
  permute_array(cell, order, scratch.int32);
}

std::size_t Particles::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace sph
