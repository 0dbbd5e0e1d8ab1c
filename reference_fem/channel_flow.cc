// The finite-element reference for steady channel flow, in the shape of deal.II's
// step-22 (Stokes), step-55 (parallel block preconditioner) and step-57 (Newton for
// Navier-Stokes). The weak form solved, per unit depth, for (u, p) with u = wall values on the
// walls and periodic in x:
//   rho ((u . grad) u, v) + mu (grad u, grad v) - (p, div v) - (q, div u) = (rho F e_x, v).
#include "channel_flow.h"

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

namespace reference_fem {

using namespace dealii;

namespace {

constexpr int dim = 2;
constexpr types::boundary_id left_boundary = 0, right_boundary = 1, lower_wall = 2, upper_wall = 3;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The block triangular preconditioner of step-22/step-55 for the saddle point system
//   [A  B^T] [u]   [f]             P = [A  B^T]
//   [B  0  ] [p] = [g],                [0  -S ],   S = B A^{-1} B^T ~ (1/mu) M_p,
// applied as  p = -S~^{-1} r_p  and  u = A~^{-1} (r_u - B^T p), with one AMG V-cycle for A~^{-1}
// and a CG solve on the pressure mass matrix for S~^{-1}. B^T p is taken from the system matrix
// itself (its product with the vector (0, p)). Variable (inner CG), so the outer solver is FGMRES.
class BlockTriangularPreconditioner {
 public:
  BlockTriangularPreconditioner(const TrilinosWrappers::SparseMatrix& system,
                                const TrilinosWrappers::BlockSparseMatrix& blocks,
                                const TrilinosWrappers::PreconditionAMG& velocity_amg,
                                const TrilinosWrappers::PreconditionJacobi& pressure_jacobi,
                                const std::vector<IndexSet>& owned_partitioning, const IndexSet& owned,
                                MPI_Comm communicator)
      : system_(system), blocks_(blocks), velocity_amg_(velocity_amg), pressure_jacobi_(pressure_jacobi),
        owned_(owned), block_source_(owned_partitioning, communicator), block_destination_(owned_partitioning, communicator),
        full_(owned, communicator), product_(owned, communicator) {}

  void vmult(TrilinosWrappers::MPI::Vector& destination, const TrilinosWrappers::MPI::Vector& source) const {
    for (const auto i : owned_) block_source_(i) = source(i);
    block_source_.compress(VectorOperation::insert);
    {  // p = -S~^{-1} r_p: S~ = (1/mu) M_p, assembled scaled into the (1,1) block
      SolverControl control(1000, 1e-8 * block_source_.block(1).l2_norm());
      SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
      block_destination_.block(1) = 0.0;
      cg.solve(blocks_.block(1, 1), block_destination_.block(1), block_source_.block(1), pressure_jacobi_);
      block_destination_.block(1) *= -1.0;
    }
    {  // r_u - B^T p
      block_destination_.block(0) = 0.0;
      block_destination_.compress(VectorOperation::insert);
      for (const auto i : owned_) full_(i) = block_destination_(i);
      full_.compress(VectorOperation::insert);
      system_.vmult(product_, full_);
      for (const auto i : owned_) full_(i) = block_source_(i) - product_(i);
      full_.compress(VectorOperation::insert);
      for (const auto i : owned_) block_source_(i) = full_(i);
      block_source_.compress(VectorOperation::insert);
    }
    velocity_amg_.vmult(block_destination_.block(0), block_source_.block(0));
    for (const auto i : owned_) destination(i) = block_destination_(i);
    destination.compress(VectorOperation::insert);
  }

 private:
  const TrilinosWrappers::SparseMatrix& system_;
  const TrilinosWrappers::BlockSparseMatrix& blocks_;
  const TrilinosWrappers::PreconditionAMG& velocity_amg_;
  const TrilinosWrappers::PreconditionJacobi& pressure_jacobi_;
  const IndexSet& owned_;
  mutable TrilinosWrappers::MPI::BlockVector block_source_, block_destination_;
  mutable TrilinosWrappers::MPI::Vector full_, product_;
};

}  // namespace

void ChannelFlowParameters::check() const {
  auto fail = [](const std::string& name, double value, const std::string& allowed) {
    std::ostringstream message;
    message << name << " = " << value << " is not allowed: " << allowed;
    throw std::invalid_argument(message.str());
  };
  if (!(channel.period > 0.0)) fail("period", channel.period, "the channel's period must be > 0 m");
  if (channel.knot_x.size() < 2 || channel.knot_x.size() != channel.knot_width.size())
    throw std::invalid_argument("channel: needs at least two knots (x, W), as many widths as positions");
  if (channel.knot_x.front() != 0.0 || std::abs(channel.knot_x.back() - channel.period) > 1e-12 * channel.period)
    fail("knot_x", channel.knot_x.front(), "the knots must run from x = 0 to x = period");
  for (std::size_t k = 0; k < channel.knot_x.size(); ++k) {
    if (!(channel.knot_width[k] > 0.0)) fail("channel width", channel.knot_width[k], "widths must be > 0 m");
    if (k > 0 && !(channel.knot_x[k] > channel.knot_x[k - 1]))
      fail("knot_x", channel.knot_x[k], "knot positions must increase");
  }
  if (!(density > 0.0)) fail("density", density, "must be > 0 kg/m^3");
  if (!(kinematic_viscosity > 0.0)) fail("kinematic_viscosity", kinematic_viscosity, "must be > 0 m^2/s");
  if (!std::isfinite(body_force)) fail("body_force", body_force, "must be finite");
  if (degree < 2 || degree > 6)
    fail("degree", degree, "the velocity degree must be in [2, 6] (Taylor-Hood needs >= 2)");
  if (cells_across < 1 || cells_across > 1024) fail("cells_across", cells_across, "must be in [1, 1024]");
  if (refinements < 0 || refinements > 10) fail("refinements", refinements, "must be in [0, 10]");
  if (corner_refinements < 0 || corner_refinements > 10)
    fail("corner_refinements", corner_refinements, "must be in [0, 10]");
  if (!(linear_tolerance > 0.0) || linear_tolerance >= 1.0)
    fail("linear_tolerance", linear_tolerance, "must be in (0, 1)");
  if (!(newton_tolerance > 0.0) || newton_tolerance >= 1.0)
    fail("newton_tolerance", newton_tolerance, "must be in (0, 1)");
  if (max_newton_iterations < 1) fail("max_newton_iterations", max_newton_iterations, "must be >= 1");
}

struct ChannelFlow::Implementation {
  ChannelFlowParameters parameters;
  MPI_Comm communicator = MPI_COMM_WORLD;
  parallel::distributed::Triangulation<dim> triangulation;
  FESystem<dim> fe;
  DoFHandler<dim> dof_handler;
  MappingQ<dim> mapping{1};  // the cells of a piecewise-linear channel are straight-sided
  int cells_across_fine = 0;

  IndexSet owned, relevant;
  std::vector<IndexSet> owned_partitioning, relevant_partitioning;
  types::global_dof_index velocity_unknowns = 0, pressure_unknowns = 0;
  AffineConstraints<double> nonzero_constraints, zero_constraints;

  TrilinosWrappers::SparseMatrix system_matrix;
  TrilinosWrappers::BlockSparseMatrix preconditioner_matrix;  // A (velocity) and M_p / mu
  TrilinosWrappers::MPI::Vector solution;                     // with ghosts
  TrilinosWrappers::MPI::Vector newton_update, system_rhs;    // owned only
  bool use_direct_solver = true;
  // The factorised Jacobian, kept while Newton contracts fast enough to reuse it.
  SolverControl direct_control{1, 0.0};
  std::unique_ptr<TrilinosWrappers::SolverDirect> factorisation;

  ChannelFlowStatistics statistics;
  double mean_pressure = 0.0;  // of `solution` (pinned at one unknown); subtracted in every output
  bool set_up = false;

  // Time stepping (BDF): the term rho alpha (u - u_history) of the discrete time derivative,
  // alpha = 1/dt, u_history = u^n (BDF1) or alpha = 3/(2 dt), u_history = (4 u^n - u^{n-1}) / 3
  // (BDF2). alpha = 0: steady.
  double bdf_alpha = 0.0, factorised_alpha = -1.0;
  TrilinosWrappers::MPI::Vector bdf_history;  // with ghosts
  double last_reduction = 1.0;                // of the last Newton step: may J be reused?
  // The residual Newton's tolerance is relative to: a solve's first residual, or in a transient
  // run the largest first residual of its steps (late steps start near round-off).
  double residual_scale = 0.0;

  explicit Implementation(const ChannelFlowParameters& p)
      : parameters(p), triangulation(MPI_COMM_WORLD), fe(FE_Q<dim>(p.degree), dim, FE_Q<dim>(p.degree - 1), 1),
        dof_handler(triangulation) {}

  double viscosity() const { return parameters.density * parameters.kinematic_viscosity; }

  // The coarse mesh is a rectangle [0, L] x [-1/2, 1/2] mapped by (x, s) -> (x, c + s W(x)):
  // the knots of W fall on vertical mesh lines, so every cell is a straight-sided quadrilateral
  // and the mesh is the channel exactly. Coarse cells along x are about as long as across the
  // narrowest section.
  void make_grid() {
    const ChannelShape& channel = parameters.channel;
    const double narrowest = *std::min_element(channel.knot_width.begin(), channel.knot_width.end());
    const double target = narrowest / parameters.cells_across;
    std::vector<std::vector<double>> steps(dim);
    for (std::size_t k = 0; k + 1 < channel.knot_x.size(); ++k) {
      const double length = channel.knot_x[k + 1] - channel.knot_x[k];
      const int cells = std::max(1, int(std::lround(length / target)));
      steps[0].insert(steps[0].end(), cells, length / cells);
    }
    steps[1].assign(parameters.cells_across, 1.0 / parameters.cells_across);
    Triangulation<dim> coarse;
    GridGenerator::subdivided_hyper_rectangle(coarse, steps, Point<dim>(0.0, -0.5),
                                              Point<dim>(channel.period, 0.5), /*colorize=*/true);
    GridTools::transform(
        [&channel](const Point<dim>& p) { return Point<dim>(p[0], channel.centre_y + p[1] * channel.width(p[0])); },
        coarse);
    triangulation.copy_triangulation(coarse);
    std::vector<GridTools::PeriodicFacePair<parallel::distributed::Triangulation<dim>::cell_iterator>> periodic;
    GridTools::collect_periodic_faces(triangulation, left_boundary, right_boundary, /*direction=*/0, periodic);
    triangulation.add_periodicity(periodic);
    const std::vector<Point<dim>> corners = reentrant_corners();
    for (int level = 0; level < parameters.corner_refinements; ++level) {
      for (const auto& cell : triangulation.active_cell_iterators()) {
        if (!cell->is_locally_owned()) continue;
        for (const unsigned int v : cell->vertex_indices())
          for (const Point<dim>& corner : corners)
            if (cell->vertex(v).distance(corner) < 1e-9 * channel.period) cell->set_refine_flag();
      }
      triangulation.execute_coarsening_and_refinement();
    }
    triangulation.refine_global(parameters.refinements);
    // The finest subdivision of a section: every cell's edges across lie on these lines.
    cells_across_fine = parameters.cells_across << (parameters.refinements + parameters.corner_refinements);
  }

  // The wall corners that bend into the fluid (interior angle > 180 degrees): interior knots
  // where the slope of W(x) increases, on both walls.
  std::vector<Point<dim>> reentrant_corners() const {
    const ChannelShape& channel = parameters.channel;
    std::vector<Point<dim>> corners;
    for (std::size_t k = 1; k + 1 < channel.knot_x.size(); ++k) {
      const double slope_before = (channel.knot_width[k] - channel.knot_width[k - 1]) /
                                  (channel.knot_x[k] - channel.knot_x[k - 1]);
      const double slope_after = (channel.knot_width[k + 1] - channel.knot_width[k]) /
                                 (channel.knot_x[k + 1] - channel.knot_x[k]);
      if (slope_after > slope_before + 1e-12) {
        corners.emplace_back(channel.knot_x[k], channel.lower_wall(channel.knot_x[k]));
        corners.emplace_back(channel.knot_x[k], channel.upper_wall(channel.knot_x[k]));
      }
    }
    return corners;
  }

  // Unknowns numbered velocity first, then pressure (two blocks); constraints: periodicity in
  // x, then the wall velocities (a corner unknown is periodic and on a wall: the wall value
  // then holds on both sides), then one pressure unknown pinned (the pressure is defined up to
  // a constant; its mean is removed after the solve).
  void setup_dofs() {
    dof_handler.distribute_dofs(fe);
    const std::vector<unsigned int> block_component = {0, 0, 1};
    DoFRenumbering::component_wise(dof_handler, block_component);
    const std::vector<types::global_dof_index> dofs_per_block =
        DoFTools::count_dofs_per_fe_block(dof_handler, block_component);
    velocity_unknowns = dofs_per_block[0], pressure_unknowns = dofs_per_block[1];
    owned = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    owned_partitioning = {owned.get_view(0, velocity_unknowns),
                          owned.get_view(velocity_unknowns, dof_handler.n_dofs())};
    relevant_partitioning = {relevant.get_view(0, velocity_unknowns),
                             relevant.get_view(velocity_unknowns, dof_handler.n_dofs())};

    const FEValuesExtractors::Vector velocities(0);
    const ComponentMask velocity_mask = fe.component_mask(velocities);
    for (AffineConstraints<double>* constraints : {&nonzero_constraints, &zero_constraints}) {
      const bool wall_values = constraints == &nonzero_constraints;
      constraints->clear();
      constraints->reinit(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, *constraints);
      DoFTools::make_periodicity_constraints(dof_handler, left_boundary, right_boundary, 0, *constraints);
      VectorTools::interpolate_boundary_values(
          mapping, dof_handler, lower_wall,
          Functions::ConstantFunction<dim>({wall_values ? parameters.lower_wall_velocity : 0.0, 0.0, 0.0}),
          *constraints, velocity_mask);
      VectorTools::interpolate_boundary_values(
          mapping, dof_handler, upper_wall,
          Functions::ConstantFunction<dim>({wall_values ? parameters.upper_wall_velocity : 0.0, 0.0, 0.0}),
          *constraints, velocity_mask);
    }
    // The lowest-numbered pressure unknown that nothing else constrains, the same on every rank.
    types::global_dof_index candidate = dof_handler.n_dofs();
    for (const auto i : owned)
      if (i >= velocity_unknowns && !zero_constraints.is_constrained(i)) {
        candidate = i;
        break;
      }
    const types::global_dof_index pinned = Utilities::MPI::min(candidate, communicator);
    for (AffineConstraints<double>* constraints : {&nonzero_constraints, &zero_constraints}) {
      if (relevant.is_element(pinned)) constraints->add_line(pinned);
      constraints->close();
    }

    const double start_direct_limit = double(parameters.direct_solver_limit);
    use_direct_solver = parameters.solver == LinearSolver::direct ||
                        (parameters.solver == LinearSolver::automatic && dof_handler.n_dofs() <= start_direct_limit);

    {  // the system matrix: all couplings of the element (the p-p block stays zero)
      TrilinosWrappers::SparsityPattern pattern(owned, owned, relevant, communicator);
      DoFTools::make_sparsity_pattern(dof_handler, pattern, zero_constraints, false,
                                      Utilities::MPI::this_mpi_process(communicator));
      pattern.compress();
      system_matrix.reinit(pattern);
    }
    if (!use_direct_solver) {  // the preconditioner's blocks: A (u-u) and M_p (p-p) only
      Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1);
      for (unsigned int c = 0; c < dim + 1; ++c)
        for (unsigned int d = 0; d < dim + 1; ++d)
          coupling[c][d] = ((c < dim && d < dim) || (c == dim && d == dim)) ? DoFTools::always : DoFTools::none;
      TrilinosWrappers::BlockSparsityPattern pattern(owned_partitioning, owned_partitioning,
                                                      relevant_partitioning, communicator);
      DoFTools::make_sparsity_pattern(dof_handler, coupling, pattern, zero_constraints, false,
                                      Utilities::MPI::this_mpi_process(communicator));
      pattern.compress();
      preconditioner_matrix.reinit(pattern);
    }
    solution.reinit(owned, relevant, communicator);
    newton_update.reinit(owned, communicator);
    system_rhs.reinit(owned, communicator);

    statistics.cells = triangulation.n_global_active_cells();
    statistics.unknowns = dof_handler.n_dofs();
    statistics.velocity_unknowns = velocity_unknowns;
    statistics.pressure_unknowns = pressure_unknowns;
    statistics.ranks = int(Utilities::MPI::n_mpi_processes(communicator));
    statistics.linear_solver = use_direct_solver ? "direct (MUMPS through Trilinos Amesos)"
                                                 : "FGMRES, block triangular preconditioner (AMG on A, CG on M_p)";
  }

  // Newton's method (step-57): at the current (u, p), the Jacobian J and the residual R of the
  // weak form, then J (du, dp) = -R with homogeneous constraints. For Stokes the residual is
  // linear in (u, p) and the first update solves it.
  void assemble(bool matrix_too) {
    const auto start = std::chrono::steady_clock::now();
    const bool convection = parameters.equations == FlowEquations::navier_stokes;
    const double rho = parameters.density, mu = viscosity(), F = parameters.body_force;
    if (matrix_too) {
      system_matrix = 0.0;
      if (!use_direct_solver) preconditioner_matrix = 0.0;
    }
    system_rhs = 0.0;
    const QGauss<dim> quadrature(parameters.degree + 1);
    FEValues<dim> fe_values(mapping, fe, quadrature, update_values | update_gradients | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell(), n_q = quadrature.size();
    FullMatrix<double> local_matrix(n, n), local_preconditioner(n, n);
    Vector<double> local_rhs(n);
    std::vector<types::global_dof_index> indices(n);
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    std::vector<Tensor<1, dim>> u_q(n_q);
    std::vector<Tensor<2, dim>> grad_u_q(n_q);
    std::vector<double> div_u_q(n_q), p_q(n_q);
    std::vector<Tensor<1, dim>> history_q(n_q);
    const bool transient = bdf_alpha > 0.0;
    std::vector<Tensor<1, dim>> phi_u(n);
    std::vector<Tensor<2, dim>> grad_phi_u(n);
    std::vector<double> div_phi_u(n), phi_p(n);
    Tensor<1, dim> force;
    force[0] = rho * F;

    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fe_values.reinit(cell);
      local_matrix = 0.0, local_preconditioner = 0.0, local_rhs = 0.0;
      fe_values[velocities].get_function_values(solution, u_q);
      fe_values[velocities].get_function_gradients(solution, grad_u_q);
      fe_values[velocities].get_function_divergences(solution, div_u_q);
      fe_values[pressure].get_function_values(solution, p_q);
      if (transient) fe_values[velocities].get_function_values(bdf_history, history_q);
      for (unsigned int q = 0; q < n_q; ++q) {
        for (unsigned int k = 0; k < n; ++k) {
          phi_u[k] = fe_values[velocities].value(k, q);
          grad_phi_u[k] = fe_values[velocities].gradient(k, q);
          div_phi_u[k] = fe_values[velocities].divergence(k, q);
          phi_p[k] = fe_values[pressure].value(k, q);
        }
        const double JxW = fe_values.JxW(q);
        const Tensor<1, dim> convective = convection ? Tensor<1, dim>(grad_u_q[q] * u_q[q]) : Tensor<1, dim>();
        for (unsigned int i = 0; i < n; ++i) {
          if (matrix_too)
            for (unsigned int j = 0; j < n; ++j) {
              double a = mu * scalar_product(grad_phi_u[j], grad_phi_u[i]);
              if (convection)
                a += rho * (grad_phi_u[j] * u_q[q] + grad_u_q[q] * phi_u[j]) * phi_u[i];
              if (transient) a += rho * bdf_alpha * phi_u[j] * phi_u[i];
              local_matrix(i, j) += (a - div_phi_u[i] * phi_p[j] - phi_p[i] * div_phi_u[j]) * JxW;
              if (!use_direct_solver)
                local_preconditioner(i, j) += (a + phi_p[i] * phi_p[j] / mu) * JxW;
            }
          // -R: the body force minus the weak form at the current state
          local_rhs(i) += (force * phi_u[i] - mu * scalar_product(grad_u_q[q], grad_phi_u[i]) -
                           rho * convective * phi_u[i] + p_q[q] * div_phi_u[i] + phi_p[i] * div_u_q[q] -
                           (transient ? rho * bdf_alpha * (u_q[q] - history_q[q]) * phi_u[i] : 0.0)) *
                          JxW;
        }
      }
      cell->get_dof_indices(indices);
      if (matrix_too) {
        zero_constraints.distribute_local_to_global(local_matrix, local_rhs, indices, system_matrix, system_rhs);
        if (!use_direct_solver)
          zero_constraints.distribute_local_to_global(local_preconditioner, indices, preconditioner_matrix);
      } else {
        zero_constraints.distribute_local_to_global(local_rhs, indices, system_rhs);
      }
    }
    if (matrix_too) {
      system_matrix.compress(VectorOperation::add);
      if (!use_direct_solver) preconditioner_matrix.compress(VectorOperation::add);
    }
    system_rhs.compress(VectorOperation::add);
    statistics.assembly_seconds += seconds_since(start);
  }

  // J du = -R. `new_matrix`: J was assembled anew (the direct solver factorises it again).
  void solve_linear_system(bool new_matrix) {
    const auto start = std::chrono::steady_clock::now();
    newton_update = 0.0;
    if (use_direct_solver) {
      if (new_matrix || !factorisation) {
        factorisation = std::make_unique<TrilinosWrappers::SolverDirect>(
            direct_control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Mumps"));
        factorisation->initialize(system_matrix);
        ++statistics.factorisations;
      }
      factorisation->solve(newton_update, system_rhs);
    } else {
      TrilinosWrappers::PreconditionAMG velocity_amg;
      {
        std::vector<std::vector<bool>> constant_modes;
        const FEValuesExtractors::Vector velocities(0);
        DoFTools::extract_constant_modes(dof_handler, fe.component_mask(velocities), constant_modes);
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.constant_modes = constant_modes;
        data.elliptic = true;
        data.higher_order_elements = true;
        data.smoother_sweeps = 2;
        data.aggregation_threshold = 0.02;
        velocity_amg.initialize(preconditioner_matrix.block(0, 0), data);
      }
      TrilinosWrappers::PreconditionJacobi pressure_jacobi;
      pressure_jacobi.initialize(preconditioner_matrix.block(1, 1));
      const BlockTriangularPreconditioner preconditioner(system_matrix, preconditioner_matrix, velocity_amg,
                                                         pressure_jacobi, owned_partitioning, owned, communicator);
      SolverControl control(5000, parameters.linear_tolerance * system_rhs.l2_norm());
      SolverFGMRES<TrilinosWrappers::MPI::Vector> fgmres(control,
                                                         SolverFGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(100));
      try {
        fgmres.solve(system_matrix, newton_update, system_rhs, preconditioner);
      } catch (const SolverControl::NoConvergence& failure) {
        std::ostringstream message;
        message << "FGMRES did not converge: residual " << failure.last_residual << " after " << failure.last_step
                << " iterations (tolerance " << control.tolerance() << ")";
        throw SolverFailure(message.str());
      }
      statistics.linear_iterations += int(control.last_step());
    }
    zero_constraints.distribute(newton_update);
    statistics.solve_seconds += seconds_since(start);
  }

  void impose_rest_state() {  // at rest, the wall values imposed
    TrilinosWrappers::MPI::Vector initial(owned, communicator);
    nonzero_constraints.distribute(initial);
    solution = initial;
  }

  // Newton's method from the current `solution`. With the direct solver, the factorised
  // Jacobian is reused (within a solve and from one time step to the next) while each Newton
  // step cuts the residual at least twentyfold: at the Reynolds numbers of microchannels the
  // convective part of J hardly changes. Otherwise J is assembled and factorised again.
  void newton_iteration() {
    assemble(false);
    const double first_residual = system_rhs.l2_norm();
    residual_scale = std::max(residual_scale, first_residual);
    double residual = first_residual;
    int iteration = 0;
    while (residual > parameters.newton_tolerance * residual_scale && residual > 0.0) {
      if (iteration == parameters.max_newton_iterations) {
        std::ostringstream message;
        message << "Newton's method did not converge in " << iteration << " iterations: residual "
                << residual / residual_scale << " of the first (tolerance " << parameters.newton_tolerance << ")";
        throw SolverFailure(message.str());
      }
      const bool new_matrix = !use_direct_solver || !factorisation || factorised_alpha != bdf_alpha ||
                              last_reduction > 0.05;
      if (new_matrix) {
        assemble(true);  // otherwise -R is in system_rhs already
        factorised_alpha = bdf_alpha;
      }
      solve_linear_system(new_matrix);
      TrilinosWrappers::MPI::Vector updated(owned, communicator);
      updated = solution;
      updated += newton_update;
      nonzero_constraints.distribute(updated);
      solution = updated;
      assemble(false);
      const double previous = residual;
      residual = system_rhs.l2_norm();
      last_reduction = residual / previous;
      ++iteration;
    }
    statistics.newton_iterations += iteration;
    statistics.final_residual =
        residual_scale > 0.0 ? std::max(statistics.final_residual, residual / residual_scale) : 0.0;
    compute_mean_pressure();
  }

  // The pressure is defined up to a constant: outputs report the one with zero mean.
  void compute_mean_pressure() {
    const QGauss<dim> quadrature(parameters.degree + 1);
    FEValues<dim> fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
    const FEValuesExtractors::Scalar pressure(dim);
    std::vector<double> p_q(quadrature.size());
    double integral = 0.0, area = 0.0;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fe_values.reinit(cell);
      fe_values[pressure].get_function_values(solution, p_q);
      for (unsigned int q = 0; q < quadrature.size(); ++q) integral += p_q[q] * fe_values.JxW(q), area += fe_values.JxW(q);
    }
    mean_pressure = Utilities::MPI::sum(integral, communicator) / Utilities::MPI::sum(area, communicator);
  }

  void set_up_once() {
    if (set_up) return;
    const auto start = std::chrono::steady_clock::now();
    make_grid();
    setup_dofs();
    statistics.setup_seconds = seconds_since(start);
    set_up = true;
  }
};

ChannelFlow::ChannelFlow(const ChannelFlowParameters& parameters) {
  parameters.check();
  implementation_ = std::make_unique<Implementation>(parameters);
}

ChannelFlow::~ChannelFlow() = default;

bool is_whole_number_of_steps(double t, double time_step) {
  const double steps = t / time_step;
  return std::abs(steps - std::round(steps)) <= 1e-9 * std::max(1.0, steps);
}

void ChannelFlow::run() {
  Implementation& flow = *implementation_;
  flow.set_up_once();
  flow.bdf_alpha = 0.0;
  flow.residual_scale = 0.0;
  flow.impose_rest_state();
  flow.newton_iteration();
}

// The start-up flow: at rest at t = 0 with the walls at their velocities and the body force on
// from t = 0+; BDF2 with a constant step (its first step BDF1), each step's nonlinear system by
// Newton. BDF2 rather than SUNDIALS' integrators here: the step is fixed by the comparison times
// and L-stable second order is what the SPH comparison needs; with a constant step the matrix is
// the same every step, so MUMPS factorises it once (twice: BDF1, then BDF2) for the whole run.
void ChannelFlow::run_transient(double time_step, const std::vector<double>& output_times,
                                const std::function<void(double)>& at_output) {
  Implementation& flow = *implementation_;
  if (!(time_step > 0.0) || !std::isfinite(time_step))
    throw std::invalid_argument("time_step = " + std::to_string(time_step) + " s: must be > 0");
  std::vector<long> output_steps;
  for (double t : output_times) {
    if (!(t > 0.0) || !is_whole_number_of_steps(t, time_step) ||
        (!output_steps.empty() && std::lround(t / time_step) <= output_steps.back()))
      throw std::invalid_argument("output time " + std::to_string(t) + " s: the output times must increase and be "
                                  "multiples of time_step = " + std::to_string(time_step) + " s");
    output_steps.push_back(std::lround(t / time_step));
  }
  flow.set_up_once();
  flow.residual_scale = 0.0;
  flow.impose_rest_state();
  TrilinosWrappers::MPI::Vector previous(flow.owned, flow.communicator), current(flow.owned, flow.communicator),
      history(flow.owned, flow.communicator);
  current = flow.solution;
  flow.bdf_history.reinit(flow.owned, flow.relevant, flow.communicator);
  std::size_t next_output = 0;
  for (long step = 1; next_output < output_steps.size(); ++step) {
    if (step == 1) {  // BDF1: alpha = 1/dt, history u^n
      flow.bdf_alpha = 1.0 / time_step;
      history = current;
    } else {  // BDF2: alpha = 3/(2 dt), history (4 u^n - u^{n-1}) / 3
      flow.bdf_alpha = 1.5 / time_step;
      history = current;
      history *= 4.0 / 3.0;
      history.add(-1.0 / 3.0, previous);
    }
    flow.bdf_history = history;
    flow.newton_iteration();  // from u^n as the first guess
    previous = current;
    current = flow.solution;
    ++flow.statistics.time_steps;
    if (step == output_steps[next_output]) {
      at_output(double(step) * time_step);
      ++next_output;
    }
  }
}

std::vector<PointValue> ChannelFlow::evaluate(const std::vector<std::array<double, 2>>& points) const {
  const Implementation& flow = *implementation_;
  std::vector<Point<dim>> locations;
  locations.reserve(points.size());
  for (const auto& point : points) locations.emplace_back(point[0], point[1]);
  Utilities::MPI::RemotePointEvaluation<dim> cache(1e-8);
  const auto values = VectorTools::point_values<dim + 1>(flow.mapping, flow.dof_handler, flow.solution, locations, cache);
  if (!cache.all_points_found()) {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!cache.point_found(i)) {
        std::ostringstream message;
        message << "point (" << points[i][0] << ", " << points[i][1] << ") m is not in the channel's mesh";
        throw std::invalid_argument(message.str());
      }
  }
  std::vector<PointValue> result(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    result[i] = {points[i][0], points[i][1], values[i][0], values[i][1], values[i][2] - flow.mean_pressure};
  return result;
}

std::vector<double> ChannelFlow::flow_rates(const std::vector<double>& x) const {
  const Implementation& flow = *implementation_;
  const ChannelShape& channel = flow.parameters.channel;
  // Along a vertical line the mesh's segments are equal fractions of the section and u is a
  // polynomial of the element's degree in y on each: Gauss with degree + 1 points is exact.
  const QGauss<1> gauss(flow.parameters.degree + 1);
  const int segments = flow.cells_across_fine;
  std::vector<std::array<double, 2>> points;
  std::vector<double> weights;
  for (double xs : x) {
    const double lower = channel.lower_wall(xs), width = channel.width(xs);
    for (int s = 0; s < segments; ++s)
      for (unsigned int q = 0; q < gauss.size(); ++q) {
        points.push_back({{xs, lower + width * (s + gauss.point(q)[0]) / segments}});
        weights.push_back(gauss.weight(q) * width / segments);
      }
  }
  const std::vector<PointValue> values = evaluate(points);
  std::vector<double> rates(x.size(), 0.0);
  const std::size_t per_section = std::size_t(segments) * gauss.size();
  for (std::size_t i = 0; i < values.size(); ++i) rates[i / per_section] += weights[i] * values[i].u;
  return rates;
}

double ChannelFlow::mean_flow_rate() const {
  return averaged_flow_rate(0.0, implementation_->parameters.channel.period);
}

double ChannelFlow::averaged_flow_rate(double x_begin, double x_end) const {
  const Implementation& flow = *implementation_;
  const QGauss<dim> quadrature(flow.parameters.degree + 1);
  FEValues<dim> fe_values(flow.mapping, flow.fe, quadrature, update_values | update_JxW_values);
  const FEValuesExtractors::Vector velocities(0);
  std::vector<Tensor<1, dim>> u_q(quadrature.size());
  double integral = 0.0;
  for (const auto& cell : flow.dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned() || cell->center()[0] < x_begin || cell->center()[0] > x_end) continue;
    fe_values.reinit(cell);
    fe_values[velocities].get_function_values(flow.solution, u_q);
    for (unsigned int q = 0; q < quadrature.size(); ++q) integral += u_q[q][0] * fe_values.JxW(q);
  }
  return Utilities::MPI::sum(integral, flow.communicator) / (x_end - x_begin);
}

ChannelFlow::VelocityError ChannelFlow::velocity_error(
    const std::function<std::array<double, 2>(double, double)>& exact) const {
  const Implementation& flow = *implementation_;
  const FEValuesExtractors::Vector velocities(0);
  double max_error = 0.0, square_integral = 0.0, area = 0.0;
  {
    const QGaussLobatto<dim> lobatto(flow.parameters.degree + 2);
    FEValues<dim> fe_values(flow.mapping, flow.fe, lobatto, update_values | update_quadrature_points);
    std::vector<Tensor<1, dim>> u_q(lobatto.size());
    for (const auto& cell : flow.dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fe_values.reinit(cell);
      fe_values[velocities].get_function_values(flow.solution, u_q);
      for (unsigned int q = 0; q < lobatto.size(); ++q) {
        const Point<dim>& x = fe_values.quadrature_point(q);
        const auto e = exact(x[0], x[1]);
        max_error = std::max(max_error, std::hypot(u_q[q][0] - e[0], u_q[q][1] - e[1]));
      }
    }
  }
  {
    const QGauss<dim> gauss(flow.parameters.degree + 2);
    FEValues<dim> fe_values(flow.mapping, flow.fe, gauss, update_values | update_quadrature_points | update_JxW_values);
    std::vector<Tensor<1, dim>> u_q(gauss.size());
    for (const auto& cell : flow.dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fe_values.reinit(cell);
      fe_values[velocities].get_function_values(flow.solution, u_q);
      for (unsigned int q = 0; q < gauss.size(); ++q) {
        const Point<dim>& x = fe_values.quadrature_point(q);
        const auto e = exact(x[0], x[1]);
        const double du = u_q[q][0] - e[0], dv = u_q[q][1] - e[1];
        square_integral += (du * du + dv * dv) * fe_values.JxW(q);
        area += fe_values.JxW(q);
      }
    }
  }
  VelocityError error;
  error.max = Utilities::MPI::max(max_error, flow.communicator);
  error.rms = std::sqrt(Utilities::MPI::sum(square_integral, flow.communicator) /
                        Utilities::MPI::sum(area, flow.communicator));
  return error;
}

void ChannelFlow::write_vtu(const std::string& path, double time) const {
  const Implementation& flow = *implementation_;
  std::vector<std::string> names = {"velocity", "velocity", "pressure"};
  std::vector<DataComponentInterpretation::DataComponentInterpretation> interpretation = {
      DataComponentInterpretation::component_is_part_of_vector, DataComponentInterpretation::component_is_part_of_vector,
      DataComponentInterpretation::component_is_scalar};
  // DataOut builds a ghosted vector of the unknowns it writes; in deal.II 9.4 that hangs on two
  // ranks when a rank's unknowns are not one contiguous range, as the velocity-then-pressure
  // numbering of the solver makes them. So the output uses a DoFHandler of its own, numbered
  // in deal.II's default (contiguous per rank) order, and the solution copied cell by cell.
  DoFHandler<dim> output_dofs(flow.triangulation);
  output_dofs.distribute_dofs(flow.fe);
  IndexSet output_relevant;
  DoFTools::extract_locally_relevant_dofs(output_dofs, output_relevant);
  const IndexSet& output_owned = output_dofs.locally_owned_dofs();
  LinearAlgebra::distributed::Vector<double> output(output_owned, output_relevant, flow.communicator);
  {
    std::vector<types::global_dof_index> solver_indices(flow.fe.n_dofs_per_cell()),
        output_indices(flow.fe.n_dofs_per_cell());
    auto output_cell = output_dofs.begin_active();
    for (auto cell = flow.dof_handler.begin_active(); cell != flow.dof_handler.end(); ++cell, ++output_cell) {
      if (!cell->is_locally_owned()) continue;
      cell->get_dof_indices(solver_indices);
      output_cell->get_dof_indices(output_indices);
      for (unsigned int k = 0; k < solver_indices.size(); ++k)
        if (output_owned.is_element(output_indices[k]))
          output(output_indices[k]) = flow.solution(solver_indices[k]) -
                                      (flow.fe.system_to_component_index(k).first == dim ? flow.mean_pressure : 0.0);
    }
    output.update_ghost_values();
  }
  DataOut<dim> data_out;
  data_out.attach_dof_handler(output_dofs);
  data_out.add_data_vector(output, names, DataOut<dim>::type_dof_data, interpretation);
  Vector<float> subdomain(flow.triangulation.n_active_cells());
  subdomain = float(flow.triangulation.locally_owned_subdomain());
  data_out.add_data_vector(subdomain, "subdomain");
  data_out.build_patches(flow.mapping, flow.parameters.degree);
  DataOutBase::VtkFlags flags;
  flags.time = time;
  flags.print_date_and_time = false;
  data_out.set_flags(flags);
  const std::string part = path + ".part";
  data_out.write_vtu_in_parallel(part, flow.communicator);
  MPI_Barrier(flow.communicator);
  if (Utilities::MPI::this_mpi_process(flow.communicator) == 0) {
    // deal.II names the time `TIME`; VTK's readers look for `TimeValue`: the same value is added
    // beside it, at full precision, in the file's (text) field data.
    std::string text;
    {
      std::ifstream in(part, std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::size_t field_data = text.find("<FieldData>");
    if (field_data == std::string::npos) throw std::runtime_error("no field data in " + part);
    std::ostringstream time_value;
    time_value.precision(17);
    time_value << "\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" << time
               << "</DataArray>";
    text.insert(field_data + std::string("<FieldData>").size(), time_value.str());
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      const int error_number = errno != 0 ? errno : EIO;
      std::remove(part.c_str());
      throw std::system_error(error_number, std::generic_category(), "cannot write '" + path + "'");
    }
  }
  if (Utilities::MPI::this_mpi_process(flow.communicator) == 0 && std::rename(part.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    std::remove(part.c_str());
    throw std::system_error(error_number, std::generic_category(), "cannot rename into '" + path + "'");
  }
  MPI_Barrier(flow.communicator);
}

ChannelFlowStatistics ChannelFlow::statistics() const { return implementation_->statistics; }

struct MpiSession::Implementation {
  Utilities::MPI::MPI_InitFinalize mpi;
  Implementation(int& argc, char**& argv) : mpi(argc, argv, 1) {}
};

MpiSession::MpiSession(int& argc, char**& argv) : implementation_(std::make_unique<Implementation>(argc, argv)) {}
MpiSession::~MpiSession() = default;

int MpiSession::rank() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  return initialised ? int(Utilities::MPI::this_mpi_process(MPI_COMM_WORLD)) : 0;
}

int MpiSession::size() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  return initialised ? int(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)) : 1;
}

void MpiSession::barrier() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace reference_fem
