// SUNDIALS-integrated startup flows (docs/physics.md section 2): the StartupProblem
// semi-discretised in y by spectral elements and integrated in time by CVODE (BDF, variable
// order and step, tolerance-driven). It implements the StartupFlow interface of the series
// solutions, so that a study takes either as its reference, and it covers what has no series:
// pulsatile forcing, moving plates with any v(t), layers of different fluids.
//
// Why spectral elements and CVODE: the series are summed to 1e-14 of U_ref, so the reference
// that stands beside them must reach 1e-8 or better. Second-order finite differences would need
// ~1e4 points for that; Lagrange elements of degree p converge like h^(2p) in the eigenvalues of
// the diffusion operator, so a hundred unknowns suffice and CVODE's dense direct solver is the
// right tool. The semi-discrete Galerkin solution starts from the L2 projection of the rest
// state onto the plates' impulsive boundary values, so even the impulsive Couette start is
// represented with its exact low modes. Element boundaries fall on the layer interfaces, where
// mu u_y is continuous in the weak form by construction.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "startup_flow.h"
#include "startup_problem.h"

namespace reference_fem {

struct StartupIntegrationSettings {
  int elements = 8;                   // across the gap, shared out over the layers (>= 1 each)
  int degree = 12;                    // polynomial degree in each element, >= 1
  double relative_tolerance = 1e-11;  // CVODE's rtol
  double absolute_tolerance = 0.0;    // m/s; 0: 1e-3 rtol U_ref
};

struct IntegrationStatistics {
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, nonlinear_iterations = 0;
  double wall_seconds = 0.0;  // spent inside CVODE and the set-up, summed over every call
};

class IntegratedStartupFlow : public StartupFlow {
 public:
  // Throws std::invalid_argument naming a bad setting or a bad problem value.
  IntegratedStartupFlow(const StartupProblem& problem, const StartupIntegrationSettings& settings = {});
  ~IntegratedStartupFlow() override;

  // Integrates to t (forwards from the last time reached; from t = 0 again for an earlier t),
  // landing exactly on t, and interpolates the element solution at y. Not thread-safe.
  std::vector<double> velocity(const std::vector<double>& y, double t) const override;
  double reference_velocity() const override;
  std::string description() const override;

  int unknowns() const;  // interior nodes: the size of the ODE system
  IntegrationStatistics statistics() const;

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace reference_fem
