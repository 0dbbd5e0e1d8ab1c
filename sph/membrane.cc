#include "membrane.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "choice_names.h"

namespace sph {

std::string to_string(SpringLaw law) {
  switch (law) {
    case SpringLaw::none: return "none";
    case SpringLaw::linear: return "linear";
    case SpringLaw::worm_like_chain: return "worm_like_chain";
    case SpringLaw::worm_like_chain_power: return "worm_like_chain_power";
  }
  return "unknown";
}

namespace {
constexpr SpringLaw spring_laws[] = {SpringLaw::none, SpringLaw::linear, SpringLaw::worm_like_chain,
                                     SpringLaw::worm_like_chain_power};
}

SpringLaw spring_law_from_string(const std::string& name) { return value_named(name, spring_laws); }
std::vector<std::string> spring_law_names() { return names_of(spring_laws); }

namespace {

// Turning angle at a vertex from the incoming edge (ax, ay) to the outgoing edge (bx, by), in
// (-pi, pi]; positive where a counterclockwise contour is convex.
double turning_angle(double ax, double ay, double bx, double by) {
  return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

double wrapped_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

// The worm-like chain of the header: f(x), f'(x) and the integral g(x) = int f dx.
double wlc_f(double x) { return 0.25 / ((1.0 - x) * (1.0 - x)) - 0.25 + x; }
double wlc_df(double x) { return 0.5 / ((1.0 - x) * (1.0 - x) * (1.0 - x)) + 1.0; }
double wlc_g(double x) { return 0.25 / (1.0 - x) - 0.25 * x + 0.5 * x * x; }
constexpr double wlc_x_cap = 0.999;  // a run that gets here has gone wrong; keep the force finite

// Tension T (N/m, > 0 stretched), tangent stiffness dT/dl and energy of one edge.
struct EdgeLaw {
  double tension = 0.0, stiffness = 0.0, energy = 0.0;
};
EdgeLaw edge_law(const MembraneLaws& laws, double l, double l0) {
  EdgeLaw e;
  const double k = laws.spring_constant;
  if (laws.spring == SpringLaw::linear) {
    e.tension = k * (l - l0);
    e.stiffness = k;
    e.energy = 0.5 * k * (l - l0) * (l - l0);
  } else if (laws.spring == SpringLaw::worm_like_chain) {
    const double l_max = laws.wlc_max_stretch * l0;
    const double x0 = l0 / l_max, x = std::min(l / l_max, wlc_x_cap);
    const double k_wlc = k * l_max / wlc_df(x0);
    e.tension = k_wlc * (wlc_f(x) - wlc_f(x0));
    e.stiffness = k_wlc * wlc_df(x) / l_max;
    e.energy = k_wlc * (l_max * (wlc_g(x) - wlc_g(x0)) - wlc_f(x0) * (l - l0));
  } else if (laws.spring == SpringLaw::worm_like_chain_power) {
    // The chain's tension at l0 balanced by a power law k_p / l^2 (Fedosov 2010's WLC-POW,
    // k_p = k_wlc f(x0) l0^2) instead of a constant: F = k_wlc [f(x) - f(x0) (l0 / l)^2].
    const double l_max = laws.wlc_max_stretch * l0;
    const double x0 = l0 / l_max, x = std::min(l / l_max, wlc_x_cap);
    const double k_wlc = k / (wlc_df(x0) / l_max + 2.0 * wlc_f(x0) / l0);
    const double r = l0 / std::max(l, 1e-3 * l0);  // as wlc_x_cap: an edge this short has gone wrong
    e.tension = k_wlc * (wlc_f(x) - wlc_f(x0) * r * r);
    e.stiffness = k_wlc * (wlc_df(x) / l_max + 2.0 * wlc_f(x0) * r * r / l);
    e.energy = k_wlc * (l_max * (wlc_g(x) - wlc_g(x0)) + wlc_f(x0) * l0 * (r - 1.0));
  }
  return e;
}

// The ring's current edges, by minimum image.
struct Edges {
  std::vector<double> ex, ey, length;
};
void current_edges(const Particles& p, const std::vector<std::uint32_t>& ring, const Domain& domain,
                   Edges& edges) {
  const std::size_t n = ring.size();
  edges.ex.resize(n);
  edges.ey.resize(n);
  edges.length.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t a = ring[k], b = ring[(k + 1) % n];
    edges.ex[k] = domain.minimum_image_dx(p.x[b] - p.x[a]);
    edges.ey[k] = domain.minimum_image_dy(p.y[b] - p.y[a]);
    edges.length[k] = std::hypot(edges.ex[k], edges.ey[k]);
  }
}

// The shoelace area from the edges alone: with X_0 = 0 and X_{k+1} = X_k + e_k,
// A = 1/2 sum_k X_k x X_{k+1} = 1/2 sum_k X_k x e_k.
double ring_area(const Edges& edges) {
  double x = 0.0, y = 0.0, twice = 0.0;
  for (std::size_t k = 0; k < edges.ex.size(); ++k) {
    twice += x * edges.ey[k] - y * edges.ex[k];
    x += edges.ex[k];
    y += edges.ey[k];
  }
  return 0.5 * twice;
}

}  // namespace

Membrane make_membrane(const Contour& contour, const MembraneLaws& laws) {
  const std::size_t n = contour.size();
  if (n < 3) throw std::invalid_argument("a membrane needs at least 3 particles");
  Membrane m;
  m.laws = laws;
  m.rest_area = contour.area();
  if (!(m.rest_area > 0.0)) throw std::invalid_argument("the membrane contour must be counterclockwise");
  m.rest_perimeter = contour.perimeter();
  m.rest_length.resize(n);
  m.rest_angle.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    m.rest_length[k] = std::hypot(contour.x[l] - contour.x[k], contour.y[l] - contour.y[k]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t before = (k + n - 1) % n, after = (k + 1) % n;
    m.rest_angle[k] = laws.bending_from_rest_shape
                          ? turning_angle(contour.x[k] - contour.x[before], contour.y[k] - contour.y[before],
                                          contour.x[after] - contour.x[k], contour.y[after] - contour.y[k])
                          : 0.0;
  }
  return m;
}

void ring_particles(const Particles& particles, std::size_t expected_size, std::vector<std::uint32_t>& index,
                    std::int32_t cell) {
  index.assign(expected_size, UINT32_MAX);
  std::size_t found = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const std::int32_t k = particles.ring[i];
    if (k < 0 || particles.cell[i] != cell) continue;
    if (static_cast<std::size_t>(k) >= expected_size || index[k] != UINT32_MAX) {
      std::ostringstream message;
      message << "membrane ring position " << k << " of particle id " << particles.id[i] << " of cell " << cell
              << " is out of range or repeated (ring of " << expected_size << ")";
      throw std::invalid_argument(message.str());
    }
    index[k] = static_cast<std::uint32_t>(i);
    ++found;
  }
  if (found != expected_size) {
    std::ostringstream message;
    message << "the membrane of cell " << cell << " has " << expected_size << " rest lengths but " << found
            << " ring particles";
    throw std::invalid_argument(message.str());
  }
}

Contour membrane_contour(const Particles& p, const std::vector<std::uint32_t>& ring, const Domain& domain) {
  Contour c;
  const std::size_t n = ring.size();
  c.x.resize(n);
  c.y.resize(n);
  if (n == 0) return c;
  c.x[0] = p.x[ring[0]];
  c.y[0] = p.y[ring[0]];
  for (std::size_t k = 1; k < n; ++k) {
    c.x[k] = c.x[k - 1] + domain.minimum_image_dx(p.x[ring[k]] - p.x[ring[k - 1]]);
    c.y[k] = c.y[k - 1] + domain.minimum_image_dy(p.y[ring[k]] - p.y[ring[k - 1]]);
  }
  return c;
}

LeakCount leaked_particles(const Particles& p, const Contour& membrane, const Domain& domain, std::int32_t cell) {
  LeakCount leaks;
  const auto [x_lo, x_hi] = std::minmax_element(membrane.x.begin(), membrane.x.end());
  const auto [y_lo, y_hi] = std::minmax_element(membrane.y.begin(), membrane.y.end());
  const double x_mid = 0.5 * (*x_lo + *x_hi);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool own = p.cell[i] == cell;  // this cell's cytoplasm and membrane
    if (is_wall(p.kind[i]) || (p.kind[i] == Kind::membrane && own)) continue;
    const double x = x_mid + domain.minimum_image_dx(p.x[i] - x_mid), y = p.y[i];
    const bool inside = x >= *x_lo && x <= *x_hi && y >= *y_lo && y <= *y_hi && membrane.contains(x, y);
    if (inside != (p.kind[i] == Kind::cytoplasm && own)) {
      if (leaks.count == 0) {
        leaks.first_id = p.id[i];
        leaks.first_x = p.x[i];
        leaks.first_y = p.y[i];
      }
      ++leaks.count;
      if (p.cell[i] >= 0 && !own) ++leaks.of_other_cells;
    }
  }
  return leaks;
}

double add_membrane_forces(Particles& p, const std::vector<std::uint32_t>& ring, const Membrane& membrane,
                           const Domain& domain) {
  const MembraneLaws& laws = membrane.laws;
  const std::size_t n = ring.size();
  thread_local Edges edges;
  thread_local std::vector<double> fx, fy;
  current_edges(p, ring, domain, edges);
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  double stiffness = 0.0;
  const double l_min = *std::min_element(edges.length.begin(), edges.length.end());

  // Springs along the edges: T e_k / l_k on x_k, the opposite on x_{k+1}.
  if (laws.spring != SpringLaw::none) {
    double spring_stiffness = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double l = edges.length[k];
      const EdgeLaw e = edge_law(laws, l, membrane.rest_length[k]);
      const double tx = e.tension * edges.ex[k] / l, ty = e.tension * edges.ey[k] / l;
      fx[k] += tx;
      fy[k] += ty;
      fx[(k + 1) % n] -= tx;
      fy[(k + 1) % n] -= ty;
      // A chain's largest mode is 4 x (axial stiffness), the string's transverse one 4 T / l.
      spring_stiffness = std::max(spring_stiffness, 4.0 * (e.stiffness + std::abs(e.tension) / l));
    }
    stiffness += spring_stiffness;
  }

  // Bending: F_j = -kb sum_k (theta_k - theta0_k) / lambda_k d theta_k / d x_j, with
  // d theta_k/d x_{k+1} = n(e_k), d theta_k/d x_{k-1} = n(e_{k-1}), d theta_k/d x_k = -(both),
  // n(e) = (-e_y, e_x) / |e|^2, lambda_k the mean rest length of the two edges at k.
  if (laws.bending_modulus > 0.0) {
    double lambda_min = 1e300;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t before = (k + n - 1) % n, after = (k + 1) % n;
      const double lambda = 0.5 * (membrane.rest_length[before] + membrane.rest_length[k]);
      lambda_min = std::min(lambda_min, lambda);
      const double theta = turning_angle(edges.ex[before], edges.ey[before], edges.ex[k], edges.ey[k]);
      const double moment = laws.bending_modulus * wrapped_angle(theta - membrane.rest_angle[k]) / lambda;
      const double l_in2 = edges.length[before] * edges.length[before], l_out2 = edges.length[k] * edges.length[k];
      const double n_in_x = -edges.ey[before] / l_in2, n_in_y = edges.ex[before] / l_in2;
      const double n_out_x = -edges.ey[k] / l_out2, n_out_y = edges.ex[k] / l_out2;
      fx[after] -= moment * n_out_x;
      fy[after] -= moment * n_out_y;
      fx[before] -= moment * n_in_x;
      fy[before] -= moment * n_in_y;
      fx[k] += moment * (n_out_x + n_in_x);
      fy[k] += moment * (n_out_y + n_in_y);
    }
    // The discrete second difference squared: largest eigenvalue 16 kb / lambda^3.
    stiffness += 16.0 * laws.bending_modulus / (lambda_min * std::min(lambda_min, l_min) * std::min(lambda_min, l_min));
  }

  // Area penalty: F_k = -kA (A - A0) / A0 dA/dx_k, dA/dx_k = (y_{k+1} - y_{k-1}, x_{k-1} - x_{k+1}) / 2.
  // Perimeter penalty: F_k = -kL (L - L0) / L0 (e^_{k-1} - e^_k).
  if (laws.area_modulus > 0.0 || laws.perimeter_modulus > 0.0) {
    double perimeter = 0.0;
    for (double l : edges.length) perimeter += l;
    const double area_factor = laws.area_modulus * (ring_area(edges) - membrane.rest_area) / membrane.rest_area;
    const double perimeter_factor =
        laws.perimeter_modulus * (perimeter - membrane.rest_perimeter) / membrane.rest_perimeter;
    double grad_a2 = 0.0, grad_l2 = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t before = (k + n - 1) % n;
      const double ax = 0.5 * (edges.ey[k] + edges.ey[before]);   // (y_{k+1} - y_{k-1}) / 2
      const double ay = -0.5 * (edges.ex[k] + edges.ex[before]);  // (x_{k-1} - x_{k+1}) / 2
      const double lx = edges.ex[before] / edges.length[before] - edges.ex[k] / edges.length[k];
      const double ly = edges.ey[before] / edges.length[before] - edges.ey[k] / edges.length[k];
      fx[k] -= area_factor * ax + perimeter_factor * lx;
      fy[k] -= area_factor * ay + perimeter_factor * ly;
      grad_a2 += ax * ax + ay * ay;
      grad_l2 += lx * lx + ly * ly;
    }
    stiffness += laws.area_modulus / membrane.rest_area * grad_a2 + std::abs(area_factor) +
                 laws.perimeter_modulus / membrane.rest_perimeter * grad_l2 + 4.0 * std::abs(perimeter_factor) / l_min;
  }

  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = ring[k];
    p.ax[i] += fx[k] / p.m[i];
    p.ay[i] += fy[k] / p.m[i];
  }
  return stiffness;
}

double membrane_energy(const Particles& p, const std::vector<std::uint32_t>& ring, const Membrane& membrane,
                       const Domain& domain) {
  const MembraneLaws& laws = membrane.laws;
  const std::size_t n = ring.size();
  Edges edges;
  current_edges(p, ring, domain, edges);
  double energy = 0.0, perimeter = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    energy += edge_law(laws, edges.length[k], membrane.rest_length[k]).energy;
    perimeter += edges.length[k];
    if (laws.bending_modulus > 0.0) {
      const std::size_t before = (k + n - 1) % n;
      const double lambda = 0.5 * (membrane.rest_length[before] + membrane.rest_length[k]);
      const double d = wrapped_angle(turning_angle(edges.ex[before], edges.ey[before], edges.ex[k], edges.ey[k]) -
                                     membrane.rest_angle[k]);
      energy += 0.5 * laws.bending_modulus * d * d / lambda;
    }
  }
  const double da = ring_area(edges) - membrane.rest_area;
  const double dl = perimeter - membrane.rest_perimeter;
  energy += 0.5 * laws.area_modulus * da * da / membrane.rest_area;
  energy += 0.5 * laws.perimeter_modulus * dl * dl / membrane.rest_perimeter;
  return energy;
}

MembraneDeformation membrane_deformation(const Particles& p, const std::vector<std::uint32_t>& ring,
                                         const Membrane& membrane, const Domain& domain) {
  const std::size_t n = ring.size();
  Edges edges;
  current_edges(p, ring, domain, edges);
  MembraneDeformation d;
  d.max_strain = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    d.max_strain = std::max(d.max_strain, edges.length[k] / membrane.rest_length[k] - 1.0);
    const std::size_t before = (k + n - 1) % n;
    const double lambda = 0.5 * (membrane.rest_length[before] + membrane.rest_length[k]);
    const double change = wrapped_angle(turning_angle(edges.ex[before], edges.ey[before], edges.ex[k], edges.ey[k]) -
                                        membrane.rest_angle[k]);
    d.bending_measure += 0.5 * change * change / lambda;
  }
  return d;
}

}  // namespace sph
