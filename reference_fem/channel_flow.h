// Steady flow through a periodic channel by finite elements (docs/physics.md section 4):
// Taylor-Hood Q(k)/Q(k-1) on a mesh of the channel's own description, periodic in x, no-slip or
// moving walls, driven by a body force; Stokes, or Navier-Stokes by Newton's method (step-57).
// Distributed over MPI ranks (parallel::distributed::Triangulation, Trilinos); a direct solver
// (MUMPS) for small systems, a block-preconditioned Krylov solver for large ones.
//
// The header holds no deal.II: studies and tests that include it compile in seconds; the solver
// lives in channel_flow.cc.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "channel_shape.h"

namespace reference_fem {

enum class FlowEquations { stokes, navier_stokes };
enum class LinearSolver { automatic, direct, krylov };

struct ChannelFlowParameters {
  ChannelShape channel;
  double density = 1e3;              // kg/m^3
  double kinematic_viscosity = 1e-6;  // m^2/s
  double body_force = 0.0;           // m/s^2 along x
  double lower_wall_velocity = 0.0, upper_wall_velocity = 0.0;  // m/s along x

  int degree = 2;          // velocity Q(degree), pressure Q(degree - 1); >= 2
  int cells_across = 4;    // coarse mesh; the coarse cells along x follow from it and the knots
  int refinements = 3;     // global refinements of the coarse mesh
  // Local refinements of the coarse mesh at the re-entrant wall corners (where the width's slope
  // increases, e.g. the throat's entry and exit), before the global ones: the corner
  // singularity limits uniform meshes to order ~1.5 in the flow rate; every level of the ladder
  // stays a uniform refinement of the same graded mesh, so Richardson extrapolation holds.
  int corner_refinements = 0;
  FlowEquations equations = FlowEquations::navier_stokes;
  LinearSolver solver = LinearSolver::automatic;
  unsigned long direct_solver_limit = 1000000;  // unknowns; automatic uses MUMPS up to this
  double linear_tolerance = 1e-12;  // Krylov: relative to the right-hand side
  double newton_tolerance = 1e-11;  // nonlinear residual relative to the first one
  int max_newton_iterations = 20;

  // Throws std::invalid_argument naming the bad parameter, its value and what is allowed.
  void check() const;
};

struct ChannelFlowStatistics {
  unsigned long cells = 0, unknowns = 0, velocity_unknowns = 0, pressure_unknowns = 0;
  int ranks = 1, newton_iterations = 0, linear_iterations = 0, factorisations = 0;
  long time_steps = 0;
  std::string linear_solver;
  double setup_seconds = 0.0, assembly_seconds = 0.0, solve_seconds = 0.0;
  double final_residual = 0.0;  // relative to the first
};

struct PointValue {
  double x = 0.0, y = 0.0, u = 0.0, v = 0.0, p = 0.0;
};

// Thrown when Newton's method or a linear solver does not converge (rbc-study exits with 3).
struct SolverFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Whether t is a whole number of steps of time_step (to 1e-9 of a step count): the times
// ChannelFlow::run_transient can land on.
bool is_whole_number_of_steps(double t, double time_step);

class ChannelFlow {
 public:
  // Collective: every MPI rank constructs and calls the same methods in the same order.
  explicit ChannelFlow(const ChannelFlowParameters& parameters);
  ~ChannelFlow();

  void run();  // make the grid, set up the unknowns, solve; throws SolverFailure
  // The start-up from rest (the walls at their velocities, the body force on from t = 0+):
  // BDF2 with a constant time_step (s), Navier-Stokes or Stokes per step by Newton; at_output(t)
  // is called at each output time (increasing multiples of time_step), when evaluate(),
  // flow_rates() and write_vtu() give the state at t.
  void run_transient(double time_step, const std::vector<double>& output_times,
                     const std::function<void(double)>& at_output);

  // The FE solution (u, v, p) at the given points (exactly, in the cell holding each point);
  // the same answer on every rank. The pressure has zero mean over the channel.
  std::vector<PointValue> evaluate(const std::vector<std::array<double, 2>>& points) const;
  // Q(x) = int u dy across the channel at each x, per unit depth (m^2/s), integrated exactly
  // (Gauss rules on the mesh's own segments of the section).
  std::vector<double> flow_rates(const std::vector<double>& x) const;
  // (1 / (x_end - x_begin)) int u dA over x_begin < x < x_end: the section flux averaged over
  // that stretch, m^2/s. Where both ends are mesh lines (the knots always are), this is the
  // flux Taylor-Hood conserves exactly: (psi, div u_h) = 0 for the pressure-space function psi
  // that ramps from 0 to 1 across the stretch, so every stretch carries the same averaged flux
  // to solver tolerance, while the pointwise Q(x) differ at the discretisation error.
  double averaged_flow_rate(double x_begin, double x_end) const;
  double mean_flow_rate() const;  // over the whole period
  // Velocity error against an exact (u, v)(x, y): the maximum over each cell's Gauss-Lobatto
  // points and the root mean square over the channel (Gauss quadrature), both in m/s.
  struct VelocityError {
    double max = 0.0, rms = 0.0;
  };
  VelocityError velocity_error(const std::function<std::array<double, 2>(double, double)>& exact) const;

  // deal.II DataOut, one .vtu for all ranks (MPI-IO), published by renaming; collective. `time`
  // (s) goes into its field data as `TimeValue` (what VTK's XML readers and ParaView report) and
  // `TIME` (deal.II's own).
  void write_vtu(const std::string& path, double time) const;
  ChannelFlowStatistics statistics() const;

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

// MPI for the executables that link deal.II (docs/architecture.md: initialise it in every one).
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  static int rank();  // of MPI_COMM_WORLD; 0 when MPI is not initialised
  static int size();
  static void barrier();

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace reference_fem
