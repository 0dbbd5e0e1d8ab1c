#include "immersed_capsule.h"

#include "reference_fem/sparse_lu.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace coupling {

using namespace dealii;
constexpr int dim = 2;

namespace {

[[noreturn]] void fail(const std::string& name, double value, const std::string& allowed) {
  std::ostringstream message;
  message << "immersed capsule: parameter '" << name << "' = " << value << "; allowed: " << allowed;
  throw std::invalid_argument(message.str());
}

// The distance from (px, py) to the polygon, > 0 inside.
double signed_distance(const sph::Contour& polygon, double px, double py) {
  double nearest = 1e300;
  const std::size_t N = polygon.size();
  for (std::size_t k = 0; k < N; ++k) {
    const double ax = polygon.x[k], ay = polygon.y[k];
    const double ex = polygon.x[(k + 1) % N] - ax, ey = polygon.y[(k + 1) % N] - ay;
    const double s = std::clamp(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(px - ax - s * ex, py - ay - s * ey));
  }
  return polygon.contains(px, py) ? nearest : -nearest;
}

// The smoothed Heaviside of the viscosity jump: 0 outside the band, 1 inside it, C1 across.
double smoothed_heaviside(double d, double eps) {
  if (d <= -eps) return 0.0;
  if (d >= eps) return 1.0;
  return 0.5 * (1.0 + d / eps + std::sin(M_PI * d / eps) / M_PI);
}

}  // namespace

void CapsuleParameters::check() const {
  if (!(period > 0.0)) fail("period", period, "> 0 m");
  if (!(width > 0.0)) fail("width", width, "> 0 m");
  if (!(viscosity > 0.0)) fail("viscosity", viscosity, "> 0 Pa s");
  if (!(viscosity_ratio > 0.0 && std::isfinite(viscosity_ratio))) fail("viscosity_ratio", viscosity_ratio, "> 0");
  if (!(viscosity_band >= 0.5 && viscosity_band <= 4.0)) fail("viscosity_band", viscosity_band, "0.5 to 4 mesh cells");
  if (!std::isfinite(body_force_density)) fail("body_force_density", body_force_density, "a finite number");
  if (rest.size() < 3) fail("rest contour size", double(rest.size()), "at least 3 markers");
  if (!(rest.area() > 0.0)) fail("rest contour area", rest.area(), "> 0 (counterclockwise)");
  if (!initial.x.empty() && initial.size() != rest.size())
    fail("initial contour size", double(initial.size()), "as many markers as the rest contour");
  if (laws.area_modulus != 0.0)
    fail("area_modulus", laws.area_modulus, "0 (the incompressible flow keeps the area; a penalty is a stiff mode)");
  if (laws.repulsion_strength != 0.0) fail("repulsion_strength", laws.repulsion_strength, "0 (no particles to repel)");
  if (degree < 2) fail("degree", degree, ">= 2 (Q(degree) / P(degree - 1) discontinuous is stable)");
  if (cells_across < 2) fail("cells_across", cells_across, ">= 2");
  if (spreading_points < 0 || spreading_points > 8) fail("spreading_points", spreading_points, "0 to 8");
  if (!(time_step_factor > 0.0 && time_step_factor <= 1.0)) fail("time_step_factor", time_step_factor, "0 < f <= 1");
  const sph::Contour& markers = initial.x.empty() ? rest : initial;
  for (std::size_t k = 0; k < markers.size(); ++k)
    if (!(markers.y[k] > y_min && markers.y[k] < y_min + width))
      fail("marker y", markers.y[k], "inside the channel, between its walls");
}

struct ImmersedCapsule::Implementation {
  CapsuleParameters parameters;
  Triangulation<dim> triangulation;
  FESystem<dim> fe;
  DoFHandler<dim> dof_handler;
  MappingQ1<dim> mapping;
  std::unique_ptr<GridTools::Cache<dim>> cache;
  AffineConstraints<double> constraints;
  SparsityPattern sparsity;
  SparseMatrix<double> stokes;        // the operator of (1) at the membrane's current place
  SparseMatrix<double> outer_stokes;  // with a contrast: the operator with mu_out everywhere
  reference_fem::SparseLu factorisation;             // of stokes, or with a contrast of an earlier one
  Vector<double> body_force_rhs;  // (rho F e_x, v), constant
  // With a viscosity contrast: the last solution (GMRES's first guess) and the iterations taken.
  Vector<double> last_solution;
  long krylov_iterations = 0;

  sph::Membrane membrane;
  sph::Particles markers;  // the membrane as particles of unit mass: their "acceleration" is G_k
  std::vector<std::uint32_t> ring;
  sph::Domain domain;
  sph::Contour contour;  // unwrapped
  double time = 0.0, time_step = 0.0;
  long steps = 0;

  explicit Implementation(const CapsuleParameters& p)
      : parameters(p), fe(FE_Q<dim>(p.degree), dim, FE_DGP<dim>(p.degree - 1), 1), dof_handler(triangulation) {
    p.check();
    make_grid();
    setup_system();
    set_up_membrane();
    assemble_stokes();
    time_step = p.time_step_factor * explicit_bound();
  }

  bool contrast() const { return parameters.viscosity_ratio != 1.0; }

  // [0, L] x [y_min, y_min + W] in square cells, periodic in x: boundary ids 0 (x = 0), 1
  // (x = L), 2 (lower wall), 3 (upper wall).
  void make_grid() {
    const double h = parameters.width / parameters.cells_across;
    const unsigned int along = std::max(2u, unsigned(std::lround(parameters.period / h)));
    GridGenerator::subdivided_hyper_rectangle(triangulation, {along, unsigned(parameters.cells_across)},
                                              Point<dim>(0.0, parameters.y_min),
                                              Point<dim>(parameters.period, parameters.y_min + parameters.width),
                                              /*colorize=*/true);
    cache = std::make_unique<GridTools::Cache<dim>>(triangulation, mapping);
  }

  // Periodicity in x, no slip on both walls, one pressure unknown pinned (the pressure of a
  // periodic channel is defined up to a constant).
  void setup_system() {
    dof_handler.distribute_dofs(fe);
    DoFRenumbering::Cuthill_McKee(dof_handler);
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    constraints.clear();
    DoFTools::make_periodicity_constraints(dof_handler, 0, 1, 0, constraints);
    for (const types::boundary_id wall : {types::boundary_id(2), types::boundary_id(3)})
      VectorTools::interpolate_boundary_values(mapping, dof_handler, wall, Functions::ZeroFunction<dim>(dim + 1),
                                               constraints, fe.component_mask(velocities));
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    bool pinned = false;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      cell->get_dof_indices(indices);
      for (unsigned int i = 0; i < indices.size() && !pinned; ++i)
        if (fe.system_to_component_index(i).first == dim && !constraints.is_constrained(indices[i])) {
          constraints.add_line(indices[i]);
          pinned = true;
        }
      if (pinned) break;
    }
    constraints.close();
    DynamicSparsityPattern pattern(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, pattern, constraints, false);
    sparsity.copy_from(pattern);
    stokes.reinit(sparsity);
    body_force_rhs.reinit(dof_handler.n_dofs());
  }

  // 2 mu_out (e(u), e(v)) - (p, div v) - (q, div u) = (rho F e_x, v): symmetric; factorised once
  // when mu is one value, and with a contrast the outer part of the operator, the contrast added at
  // each solve (add_viscosity_contrast).
  void assemble_stokes() {
    const QGauss<dim> quadrature(parameters.degree + 1);
    FEValues<dim> fe_values(mapping, fe, quadrature, update_values | update_gradients | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> local_matrix(n, n);
    Vector<double> local_rhs(n);
    std::vector<types::global_dof_index> indices(n);
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    const double mu = parameters.viscosity, f = parameters.body_force_density;
    // The pressure unknowns are p / scale, scale = mu / h, so that the divergence blocks are of the
    // viscous block's size (unscaled they are h / mu times it; only the velocity is read).
    const double scale = mu * parameters.cells_across / parameters.width;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      fe_values.reinit(cell);
      local_matrix = 0.0;
      local_rhs = 0.0;
      for (unsigned int q = 0; q < quadrature.size(); ++q) {
        const double dx = fe_values.JxW(q);
        for (unsigned int i = 0; i < n; ++i) {
          const SymmetricTensor<2, dim> e_v = fe_values[velocities].symmetric_gradient(i, q);
          const double div_v = fe_values[velocities].divergence(i, q), q_i = fe_values[pressure].value(i, q);
          for (unsigned int j = 0; j < n; ++j)
            local_matrix(i, j) += (2.0 * mu * (e_v * fe_values[velocities].symmetric_gradient(j, q)) -
                                   scale * (fe_values[pressure].value(j, q) * div_v +
                                            q_i * fe_values[velocities].divergence(j, q))) * dx;
          local_rhs(i) += f * fe_values[velocities].value(i, q)[0] * dx;
        }
      }
      cell->get_dof_indices(indices);
      constraints.distribute_local_to_global(local_matrix, local_rhs, indices, stokes, body_force_rhs);
    }
    if (contrast()) {
      outer_stokes.reinit(sparsity);
      outer_stokes.copy_from(stokes);
      add_viscosity_contrast(contour);
      last_solution.reinit(dof_handler.n_dofs());
    }
    factorisation.factorise(stokes);
  }

  // stokes = outer_stokes + 2 (mu_in - mu_out) (H e(u), e(v)), H the smoothed indicator of the
  // inside of the polygon `at` (header): only the cells within the band of the membrane change.
  // x of a quadrature point is taken at its periodic image nearest the polygon's centre.
  void add_viscosity_contrast(const sph::Contour& at) {
    stokes.copy_from(outer_stokes);
    const double h = parameters.width / parameters.cells_across, eps = parameters.viscosity_band * h;
    const double reach = eps + 2.0 * h;  // a cell any of whose points is in the band is within this of the polygon
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (std::size_t k = 0; k < at.size(); ++k) {
      x_lo = std::min(x_lo, at.x[k]), x_hi = std::max(x_hi, at.x[k]);
      y_lo = std::min(y_lo, at.y[k]), y_hi = std::max(y_hi, at.y[k]);
    }
    const double centre = 0.5 * (x_lo + x_hi), L = parameters.period;
    auto image = [&](double x) { return x + L * std::round((centre - x) / L); };
    const QGauss<dim> quadrature(parameters.degree + 1);
    FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients | update_quadrature_points | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> local_matrix(n, n);
    std::vector<types::global_dof_index> indices(n);
    const FEValuesExtractors::Vector velocities(0);
    const double jump = parameters.viscosity * (parameters.viscosity_ratio - 1.0);
    std::vector<SymmetricTensor<2, dim>> e(n);
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      const Point<dim> c = cell->center();
      const double cx = image(c[0]);
      if (cx < x_lo - reach || cx > x_hi + reach || c[1] < y_lo - reach || c[1] > y_hi + reach) continue;
      fe_values.reinit(cell);
      local_matrix = 0.0;
      bool touched = false;
      for (unsigned int q = 0; q < quadrature.size(); ++q) {
        const Point<dim>& x = fe_values.quadrature_point(q);
        const double H = smoothed_heaviside(signed_distance(at, image(x[0]), x[1]), eps);
        if (H == 0.0) continue;
        touched = true;
        const double weight = 2.0 * jump * H * fe_values.JxW(q);
        for (unsigned int i = 0; i < n; ++i) e[i] = fe_values[velocities].symmetric_gradient(i, q);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j) local_matrix(i, j) += weight * (e[i] * e[j]);
      }
      if (!touched) continue;
      cell->get_dof_indices(indices);
      constraints.distribute_local_to_global(local_matrix, indices, stokes);
    }
  }

  // With a contrast: the operator at the polygon `at`, solved by GMRES (right-preconditioned, so
  // that the tolerance is on the true residual) with the factorisation of an earlier operator as
  // preconditioner, from the last solution; refactorised when that takes more than a few
  // iterations (for the next solves) or fails to converge (then solved directly).
  Vector<double> solve_with_contrast(const sph::Contour& at, const Vector<double>& rhs) {
    add_viscosity_contrast(at);
    constexpr unsigned int refactorise_after = 5, most = 40;
    Vector<double> solution(last_solution);
    constraints.set_zero(solution);
    SolverControl control(most, 1e-8 * rhs.l2_norm(), false, false);
    SolverGMRES<Vector<double>> gmres(control, SolverGMRES<Vector<double>>::AdditionalData(most + 2, true));
    bool converged = true;
    try {
      gmres.solve(stokes, solution, rhs, factorisation);
    } catch (const SolverControl::NoConvergence&) {
      converged = false;
    }
    krylov_iterations += control.last_step();
    if (!converged || control.last_step() > refactorise_after) {
      factorisation.factorise(stokes);
      if (!converged) factorisation.solve(solution, rhs);
    }
    last_solution = solution;
    return solution;
  }

  void set_up_membrane() {
    domain.x_min = 0.0;
    domain.period_x = parameters.period;
    domain.y_min = parameters.y_min;
    domain.y_max = parameters.y_min + parameters.width;
    membrane = sph::make_membrane(parameters.rest, parameters.laws);
    contour = parameters.initial.x.empty() ? parameters.rest : parameters.initial;
    for (std::size_t k = 0; k < contour.size(); ++k) {
      markers.add(sph::Kind::membrane, contour.x[k], contour.y[k], 1.0, 1.0, 0.0);
      markers.ring[k] = std::int32_t(k);
    }
    sph::ring_particles(markers, contour.size(), ring);
  }

  // The membrane forces G_k at the markers `at` (N/m): -dE/dX_k.
  std::vector<std::array<double, 2>> membrane_forces(const sph::Contour& at, double* stiffness = nullptr) {
    for (std::size_t k = 0; k < at.size(); ++k) {
      markers.x[k] = at.x[k];
      markers.y[k] = at.y[k];
      markers.ax[k] = markers.ay[k] = 0.0;
    }
    const double k_eff = sph::add_membrane_forces(markers, ring, membrane, domain);
    if (stiffness) *stiffness = k_eff;
    std::vector<std::array<double, 2>> forces(at.size());
    for (std::size_t k = 0; k < at.size(); ++k) forces[k] = {markers.ax[k], markers.ay[k]};
    return forces;
  }

  Point<dim> wrapped(double x, double y) const { return Point<dim>(domain.wrap_x(x), y); }

  // The cell holding point P and P's reference coordinates, searched from the cell `hint` held
  // (a marker moves less than a cell per step), which is updated.
  std::pair<DoFHandler<dim>::active_cell_iterator, Point<dim>> locate(const Point<dim>& p,
                                                                      Triangulation<dim>::active_cell_iterator& hint) const {
    std::pair<Triangulation<dim>::active_cell_iterator, Point<dim>> found;
    try {
      found = GridTools::find_active_cell_around_point(*cache, p, hint);
    } catch (const std::exception&) {
      found.first = triangulation.end();
    }
    if (found.first == triangulation.end()) {
      std::ostringstream message;
      message << "immersed capsule: a marker left the channel, at (" << p[0] << ", " << p[1] << ") m";
      throw std::runtime_error(message.str());
    }
    hint = found.first;
    return {DoFHandler<dim>::active_cell_iterator(&triangulation, found.first->level(), found.first->index(),
                                                  &dof_handler),
            GeometryInfo<dim>::project_to_unit_cell(found.second)};
  }
  mutable std::vector<Triangulation<dim>::active_cell_iterator> hints;  // one per marker

  Triangulation<dim>::active_cell_iterator& hint(std::size_t k) const {
    if (hints.size() <= k) hints.resize(k + 1, triangulation.begin_active());
    return hints[k];
  }

  // The Stokes solution with the membrane forces G_k at the markers X_k: (1) in weak form as
  // Boffi, Gastaldi & Heltai take it, int_Gamma g(s) . v(X(s)) ds along the polygon X(s) through
  // the markers, g(s) the force per unit length, linear along each edge between the markers'
  // g_k = G_k / (half the two edges at k) (so that int g ds = sum G_k), with
  // `spreading_points` Gauss points per edge; 0: at the markers only, sum_k G_k . v(X_k). The
  // velocity shape functions at a point are their values on the reference cell (the element is
  // primitive and the mapping does not enter values).
  Vector<double> solve(const sph::Contour& at, const std::vector<std::array<double, 2>>& forces) {
    Vector<double> rhs(body_force_rhs);
    const unsigned int n = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> indices(n);
    Vector<double> local(n);
    auto spread = [&](double x, double y, double gx, double gy, std::size_t hint_index) {
      const auto [cell, reference] = locate(wrapped(x, y), hint(hint_index));
      for (unsigned int i = 0; i < n; ++i) {
        const unsigned int component = fe.system_to_component_index(i).first;
        local(i) = component == 0 ? gx * fe.shape_value(i, reference)
                   : component == 1 ? gy * fe.shape_value(i, reference) : 0.0;
      }
      cell->get_dof_indices(indices);
      constraints.distribute_local_to_global(local, indices, rhs);
    };
    const std::size_t N = at.size();
    if (parameters.spreading_points == 0) {
      for (std::size_t k = 0; k < N; ++k) spread(at.x[k], at.y[k], forces[k][0], forces[k][1], k);
    } else {
      const QGauss<1> gauss(unsigned(parameters.spreading_points));
      std::vector<double> length(N), half(N);
      for (std::size_t k = 0; k < N; ++k)
        length[k] = std::hypot(at.x[(k + 1) % N] - at.x[k], at.y[(k + 1) % N] - at.y[k]);
      for (std::size_t k = 0; k < N; ++k) half[k] = 0.5 * (length[(k + N - 1) % N] + length[k]);
      for (std::size_t k = 0; k < N; ++k) {
        const std::size_t b = (k + 1) % N;
        for (unsigned int q = 0; q < gauss.size(); ++q) {
          const double xi = gauss.point(q)[0], w = gauss.weight(q) * length[k];
          const double x = at.x[k] + xi * (at.x[b] - at.x[k]), y = at.y[k] + xi * (at.y[b] - at.y[k]);
          const double gx = (1.0 - xi) * forces[k][0] / half[k] + xi * forces[b][0] / half[b];
          const double gy = (1.0 - xi) * forces[k][1] / half[k] + xi * forces[b][1] / half[b];
          spread(x, y, w * gx, w * gy, k);
        }
      }
    }
    Vector<double> solution(rhs.size());
    if (contrast())
      solution = solve_with_contrast(at, rhs);
    else
      factorisation.solve(solution, rhs);
    constraints.distribute(solution);
    return solution;
  }

  // The FE velocity at points (the first `hinted` of them are markers, searched from their hints).
  std::vector<std::array<double, 2>> velocities(const Vector<double>& solution, const std::vector<Point<dim>>& points,
                                                std::size_t hinted = 0) const {
    std::vector<std::array<double, 2>> u(points.size(), {0.0, 0.0});
    const unsigned int n = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> indices(n);
    Triangulation<dim>::active_cell_iterator free_hint = triangulation.begin_active();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto [cell, reference] = locate(points[k], k < hinted ? hint(k) : free_hint);
      cell->get_dof_indices(indices);
      for (unsigned int i = 0; i < n; ++i) {
        const unsigned int component = fe.system_to_component_index(i).first;
        if (component < dim) u[k][component] += solution(indices[i]) * fe.shape_value(i, reference);
      }
    }
    return u;
  }

  std::vector<Point<dim>> points_of(const sph::Contour& at) const {
    std::vector<Point<dim>> points;
    for (std::size_t k = 0; k < at.size(); ++k) points.push_back(wrapped(at.x[k], at.y[k]));
    return points;
  }

  std::vector<std::array<double, 2>> marker_velocities(const sph::Contour& at) {
    return velocities(solve(at, membrane_forces(at)), points_of(at), at.size());
  }

  // Heun's method on dX/dt = M G(X) (M the mobility of the discrete Stokes problem) is stable
  // for dt lambda <= 2, lambda the largest eigenvalue of M K, K the membrane's stiffness; bounded
  // by k_eff (sph/membrane.h's estimate of K's largest eigenvalue) times the self-mobility of a
  // marker, the velocity a unit point force gives at its own point (measured on this mesh, at
  // marker 0, in both directions).
  double explicit_bound() {
    double k_eff = 0.0;
    (void)membrane_forces(contour, &k_eff);
    if (!(k_eff > 0.0)) return 1e300;  // no membrane law: the markers just follow the flow
    double mobility = 0.0;
    const Vector<double> without = solve(contour, std::vector<std::array<double, 2>>(contour.size(), {0.0, 0.0}));
    for (int direction = 0; direction < dim; ++direction) {
      std::vector<std::array<double, 2>> unit(contour.size(), {0.0, 0.0});
      unit[0][direction] = 1.0;
      Vector<double> with = solve(contour, unit);
      with -= without;  // the response to the unit force alone
      mobility = std::max(mobility, std::abs(velocities(with, {wrapped(contour.x[0], contour.y[0])}, 1)[0][direction]));
    }
    return 2.0 / (k_eff * mobility);
  }

  // One Heun step: X* = X + dt u(X), X <- X + dt/2 (u(X) + u(X*)).
  void step(double dt) {
    const auto u1 = marker_velocities(contour);
    sph::Contour predicted = contour;
    for (std::size_t k = 0; k < contour.size(); ++k) {
      predicted.x[k] += dt * u1[k][0];
      predicted.y[k] += dt * u1[k][1];
    }
    const auto u2 = marker_velocities(predicted);
    for (std::size_t k = 0; k < contour.size(); ++k) {
      contour.x[k] += 0.5 * dt * (u1[k][0] + u2[k][0]);
      contour.y[k] += 0.5 * dt * (u1[k][1] + u2[k][1]);
    }
  }
};

ImmersedCapsule::ImmersedCapsule(const CapsuleParameters& parameters)
    : implementation_(std::make_unique<Implementation>(parameters)) {}
ImmersedCapsule::~ImmersedCapsule() = default;

void ImmersedCapsule::advance_to(double t) {
  Implementation& c = *implementation_;
  while (c.time < t) {
    const double remaining = t - c.time;
    const bool last = remaining <= c.time_step * (1.0 + 1e-12);
    const double dt = last ? remaining : remaining < 2.0 * c.time_step ? 0.5 * remaining : c.time_step;
    c.step(dt);
    c.time = last ? t : c.time + dt;
    ++c.steps;
  }
}

double ImmersedCapsule::time() const { return implementation_->time; }
long ImmersedCapsule::steps() const { return implementation_->steps; }
double ImmersedCapsule::time_step() const { return implementation_->time_step; }
const sph::Contour& ImmersedCapsule::contour() const { return implementation_->contour; }
unsigned long ImmersedCapsule::unknowns() const { return implementation_->dof_handler.n_dofs(); }
long ImmersedCapsule::factorisations() const { return implementation_->factorisation.factorisations(); }
long ImmersedCapsule::krylov_iterations() const { return implementation_->krylov_iterations; }

std::vector<std::array<double, 2>> ImmersedCapsule::marker_velocities() const {
  return implementation_->marker_velocities(implementation_->contour);
}

std::array<double, 2> ImmersedCapsule::mean_velocity() const {
  const auto u = marker_velocities();
  std::array<double, 2> mean{0.0, 0.0};
  for (const auto& v : u) mean[0] += v[0], mean[1] += v[1];
  mean[0] /= double(u.size());
  mean[1] /= double(u.size());
  return mean;
}

std::vector<std::array<double, 2>> ImmersedCapsule::velocity_at(const std::vector<std::array<double, 2>>& points) const {
  Implementation& c = *implementation_;
  std::vector<Point<dim>> at;
  for (const auto& p : points) at.push_back(c.wrapped(p[0], p[1]));
  return c.velocities(c.solve(c.contour, c.membrane_forces(c.contour)), at);
}

}  // namespace coupling
