#include "startup_integration.h"

#include "gauss_legendre.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace reference_fem {

namespace {

// Legendre polynomials P_0..P_n and their derivatives at xi (Bonnet's recursion).
void legendre(int n, double xi, Eigen::VectorXd& P, Eigen::VectorXd& dP) {
  P.resize(n + 1), dP.resize(n + 1);
  P(0) = 1.0, dP(0) = 0.0;
  if (n == 0) return;
  P(1) = xi, dP(1) = 1.0;
  for (int k = 1; k < n; ++k) {
    P(k + 1) = ((2.0 * k + 1.0) * xi * P(k) - k * P(k - 1)) / (k + 1.0);
    dP(k + 1) = dP(k - 1) + (2.0 * k + 1.0) * P(k);
  }
}

// The Lagrange basis of degree p on the Chebyshev-Gauss-Lobatto nodes of [-1, 1] (any p + 1
// distinct nodes span the same space; these keep it well conditioned), expressed in Legendre
// polynomials: l_j(xi) = sum_m C(m, j) P_m(xi), C = V^{-1}, V(i, m) = P_m(xi_i).
struct ReferenceElement {
  int degree = 0;
  Eigen::VectorXd nodes;
  Eigen::MatrixXd coefficients;

  explicit ReferenceElement(int p) : degree(p), nodes(p + 1) {
    for (int j = 0; j <= p; ++j) nodes(j) = -std::cos(M_PI * j / p);
    Eigen::MatrixXd V(p + 1, p + 1);
    Eigen::VectorXd P, dP;
    for (int i = 0; i <= p; ++i) {
      legendre(p, nodes(i), P, dP);
      V.row(i) = P.transpose();
    }
    coefficients = V.inverse();
  }
  void basis(double xi, Eigen::VectorXd& value, Eigen::VectorXd& derivative) const {
    Eigen::VectorXd P, dP;
    legendre(degree, xi, P, dP);
    value = coefficients.transpose() * P;
    derivative = coefficients.transpose() * dP;
  }
};

void check_cvode(int flag, const char* call) {
  if (flag < 0) {
    std::ostringstream message;
    message << "CVODE: " << call << " failed with flag " << flag << " (" << CVodeGetReturnFlagName(flag) << ")";
    throw std::runtime_error(message.str());
  }
}

}  // namespace

struct IntegratedStartupFlow::Implementation {
  StartupProblem problem;
  StartupIntegrationSettings settings;
  ReferenceElement element;
  std::vector<double> element_edges;  // y of the element boundaries, lower plate to upper
  int nodes = 0;                      // global nodes, both plates included
  double reference_velocity = 0.0;

  // The semi-discrete system on the interior nodes I, the plates' nodes B = {0, N-1}:
  //   M_II u_I' = -K_II u_I - K_IB u_B(t) - M_IB u_B'(t) + F(t) b_I,
  // M the mass matrix (weight rho), K the stiffness (weight mu), b_i = int rho phi_i.
  // Stored premultiplied by M_II^{-1}: u_I' = J u_I - G_K u_B - G_M u_B' + F g.
  Eigen::MatrixXd jacobian, stiffness_lift, mass_lift;
  Eigen::VectorXd force_load, initial_state;

  SUNContext context = nullptr;
  void* cvode = nullptr;
  N_Vector state = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  double time_reached = 0.0;
  double setup_seconds = 0.0, integration_seconds = 0.0;
  long jacobian_calls = 0;

  Implementation(const StartupProblem& p, const StartupIntegrationSettings& s)
      : problem(p), settings(s), element(check_settings(p, s).degree) {
    const auto start = std::chrono::steady_clock::now();
    reference_velocity = problem.reference_velocity();
    if (settings.absolute_tolerance == 0.0)
      settings.absolute_tolerance = 1e-3 * settings.relative_tolerance * reference_velocity;
    assemble_system();
    create_integrator();
    setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  ~Implementation() {
    if (cvode) CVodeFree(&cvode);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (matrix) SUNMatDestroy(matrix);
    if (state) N_VDestroy(state);
    if (context) SUNContext_Free(&context);
  }

  static const StartupIntegrationSettings& check_settings(const StartupProblem& problem,
                                                          const StartupIntegrationSettings& s) {
    problem.check();
    if (s.elements < int(problem.layers.size()) || s.elements > 10000)
      throw std::invalid_argument("startup integration: elements must be between the number of layers (" +
                                  std::to_string(problem.layers.size()) + ") and 10000, got " +
                                  std::to_string(s.elements));
    if (s.degree < 1 || s.degree > 32)
      throw std::invalid_argument("startup integration: degree must be in [1, 32], got " + std::to_string(s.degree));
    if (!(s.relative_tolerance > 0.0) || s.relative_tolerance >= 1.0)
      throw std::invalid_argument("startup integration: relative_tolerance must be in (0, 1), got " +
                                  std::to_string(s.relative_tolerance));
    if (!(s.absolute_tolerance >= 0.0))
      throw std::invalid_argument("startup integration: absolute_tolerance must be >= 0, got " +
                                  std::to_string(s.absolute_tolerance));
    return s;
  }

  // Elements shared out over the layers in proportion to their thickness, edges on interfaces.
  void make_elements(std::vector<int>& layer_of_element) {
    const double l = problem.gap();
    std::vector<int> count(problem.layers.size(), 1);
    int remaining = settings.elements - int(problem.layers.size());
    for (std::size_t k = 0; k < problem.layers.size(); ++k) {
      const int extra = int(std::floor(remaining * problem.layers[k].thickness / l));
      count[k] += extra;
    }
    int given = 0;
    for (int c : count) given += c;
    for (std::size_t k = 0; given < settings.elements; k = (k + 1) % count.size()) ++count[k], ++given;
    element_edges = {0.0};
    double y0 = 0.0;
    for (std::size_t k = 0; k < problem.layers.size(); ++k) {
      for (int e = 1; e <= count[k]; ++e) {
        element_edges.push_back(y0 + problem.layers[k].thickness * e / count[k]);
        layer_of_element.push_back(int(k));
      }
      y0 += problem.layers[k].thickness;
    }
    element_edges.back() = l;
  }

  void assemble_system() {
    std::vector<int> layer_of_element;
    make_elements(layer_of_element);
    const int p = element.degree, n_elements = int(layer_of_element.size());
    nodes = n_elements * p + 1;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nodes, nodes), K = Eigen::MatrixXd::Zero(nodes, nodes);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(nodes);
    Eigen::VectorXd points, weights, phi, dphi;
    gauss_legendre(p + 1, points, weights);  // exact for the degree-2p mass integrand
    for (int e = 0; e < n_elements; ++e) {
      const FluidLayer& fluid = problem.layers[layer_of_element[e]];
      const double jacobian_y = 0.5 * (element_edges[e + 1] - element_edges[e]);  // dy/dxi
      for (int q = 0; q < points.size(); ++q) {
        element.basis(points(q), phi, dphi);
        for (int i = 0; i <= p; ++i) {
          b(e * p + i) += weights(q) * fluid.density * phi(i) * jacobian_y;
          for (int j = 0; j <= p; ++j) {
            M(e * p + i, e * p + j) += weights(q) * fluid.density * phi(i) * phi(j) * jacobian_y;
            K(e * p + i, e * p + j) += weights(q) * fluid.dynamic_viscosity * dphi(i) * dphi(j) / jacobian_y;
          }
        }
      }
    }
    const int n = nodes - 2;
    const Eigen::MatrixXd M_II = M.block(1, 1, n, n), K_II = K.block(1, 1, n, n);
    Eigen::MatrixXd M_IB(n, 2), K_IB(n, 2);
    M_IB << M.block(1, 0, n, 1), M.block(1, nodes - 1, n, 1);
    K_IB << K.block(1, 0, n, 1), K.block(1, nodes - 1, n, 1);
    const Eigen::LLT<Eigen::MatrixXd> mass(M_II);
    jacobian = -mass.solve(K_II);
    stiffness_lift = mass.solve(K_IB);
    mass_lift = mass.solve(M_IB);
    force_load = mass.solve(b.segment(1, n));
    // t = 0+: the L2 projection of the fluid at rest onto the plates' impulsive values.
    initial_state = -mass_lift * plate_velocities(0.0, true);
  }

  // u_B = (v_lower, v_upper) at t; `start`: their limits t -> 0+ (the impulsive start).
  Eigen::Vector2d plate_velocities(double t, bool start = false) const {
    if (start) return {problem.lower_wall_velocity.mean, problem.upper_wall_velocity.mean};
    return {problem.lower_wall_velocity.value(t), problem.upper_wall_velocity.value(t)};
  }

  static int right_hand_side(sunrealtype t, N_Vector u, N_Vector u_dot, void* data) {
    const Implementation& self = *static_cast<const Implementation*>(data);
    const int n = int(N_VGetLength_Serial(u));
    const Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer_Serial(u), n);
    Eigen::Map<Eigen::VectorXd> rate(N_VGetArrayPointer_Serial(u_dot), n);
    const Eigen::Vector2d plates = self.plate_velocities(t);
    const Eigen::Vector2d plate_rates(self.problem.lower_wall_velocity.derivative(t),
                                      self.problem.upper_wall_velocity.derivative(t));
    rate.noalias() = self.jacobian * state;
    rate.noalias() -= self.stiffness_lift * plates;
    rate.noalias() -= self.mass_lift * plate_rates;
    rate.noalias() += self.problem.body_force.value(t) * self.force_load;
    return 0;
  }

  static int jacobian_function(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector,
                               N_Vector) {
    Implementation& self = *static_cast<Implementation*>(data);
    const int n = int(self.jacobian.rows());
    for (int j = 0; j < n; ++j) {
      sunrealtype* column = SUNDenseMatrix_Column(J, j);
      for (int i = 0; i < n; ++i) column[i] = self.jacobian(i, j);
    }
    ++self.jacobian_calls;
    return 0;
  }

  void create_integrator() {
    const int n = nodes - 2;
    check_cvode(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    state = N_VNew_Serial(n, context);
    cvode = CVodeCreate(CV_BDF, context);
    if (!state || !cvode) throw std::runtime_error("CVODE: out of memory");
    matrix = SUNDenseMatrix(n, n, context);
    linear_solver = SUNLinSol_Dense(state, matrix, context);
    load_initial_state();
    check_cvode(CVodeInit(cvode, right_hand_side, 0.0, state), "CVodeInit");
    check_cvode(CVodeSStolerances(cvode, settings.relative_tolerance, settings.absolute_tolerance),
                "CVodeSStolerances");
    check_cvode(CVodeSetUserData(cvode, this), "CVodeSetUserData");
    check_cvode(CVodeSetLinearSolver(cvode, linear_solver, matrix), "CVodeSetLinearSolver");
    check_cvode(CVodeSetJacFn(cvode, jacobian_function), "CVodeSetJacFn");
    check_cvode(CVodeSetMaxNumSteps(cvode, 1000000), "CVodeSetMaxNumSteps");
  }

  void load_initial_state() {
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer_Serial(state), nodes - 2) = initial_state;
  }

  void integrate_to(double t) {
    if (t == time_reached) return;
    const auto start = std::chrono::steady_clock::now();
    if (t < time_reached) {  // CVODE integrates forwards only: start again from t = 0+
      load_initial_state();
      check_cvode(CVodeReInit(cvode, 0.0, state), "CVodeReInit");
      time_reached = 0.0;
    }
    if (t > 0.0) {
      check_cvode(CVodeSetStopTime(cvode, t), "CVodeSetStopTime");
      sunrealtype reached = time_reached;
      check_cvode(CVode(cvode, t, state, &reached, CV_NORMAL), "CVode");
      time_reached = t;
    }
    integration_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // u(y) at the time reached (> 0): the element interpolant, the plates' values at the ends.
  double interpolate(double y) const {
    const Eigen::Vector2d plates = plate_velocities(time_reached);
    if (y <= 0.0) return plates(0);
    if (y >= problem.gap()) return plates(1);
    std::size_t e = 0;
    while (e + 2 < element_edges.size() && y > element_edges[e + 1]) ++e;
    const double a = element_edges[e], b = element_edges[e + 1];
    Eigen::VectorXd phi, dphi;
    element.basis(2.0 * (y - a) / (b - a) - 1.0, phi, dphi);
    const double* interior = N_VGetArrayPointer_Serial(state);
    const int p = element.degree;
    double u = 0.0;
    for (int j = 0; j <= p; ++j) {
      const int node = int(e) * p + j;
      const double value = node == 0 ? plates(0) : node == nodes - 1 ? plates(1) : interior[node - 1];
      u += value * phi(j);
    }
    return u;
  }
};

IntegratedStartupFlow::IntegratedStartupFlow(const StartupProblem& problem, const StartupIntegrationSettings& settings)
    : implementation_(std::make_unique<Implementation>(problem, settings)) {}

IntegratedStartupFlow::~IntegratedStartupFlow() = default;

std::vector<double> IntegratedStartupFlow::velocity(const std::vector<double>& y, double t) const {
  if (!(t >= 0.0) || !std::isfinite(t))
    throw std::invalid_argument("integrated startup flow: time must be >= 0, got " + std::to_string(t));
  if (t == 0.0) return std::vector<double>(y.size(), 0.0);  // at rest; the driving starts at t = 0
  implementation_->integrate_to(t);
  std::vector<double> u(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) u[i] = implementation_->interpolate(y[i]);
  return u;
}

double IntegratedStartupFlow::reference_velocity() const { return implementation_->reference_velocity; }

std::string IntegratedStartupFlow::description() const {
  std::ostringstream text;
  text << implementation_->problem.description() << "; spectral elements (" << implementation_->settings.elements
       << " x degree " << implementation_->element.degree << ") integrated by SUNDIALS CVODE (BDF, rtol "
       << implementation_->settings.relative_tolerance << ")";
  return text.str();
}

int IntegratedStartupFlow::unknowns() const { return implementation_->nodes - 2; }

IntegrationStatistics IntegratedStartupFlow::statistics() const {
  IntegrationStatistics s;
  void* cvode = implementation_->cvode;
  CVodeGetNumSteps(cvode, &s.steps);
  CVodeGetNumRhsEvals(cvode, &s.rhs_evaluations);
  CVodeGetNumNonlinSolvIters(cvode, &s.nonlinear_iterations);
  s.jacobian_evaluations = implementation_->jacobian_calls;
  s.wall_seconds = implementation_->setup_seconds + implementation_->integration_seconds;
  return s;
}

}  // namespace reference_fem
