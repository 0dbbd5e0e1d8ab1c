// Startup flows between parallel plates (docs/physics.md section 2, Morris 1997): the exact series
// solutions of u_t = nu u_yy + F on 0 < y < l, fluid at rest at t = 0. One description of each
// exact solution, read by the studies, the tests and the plots alike. A SUNDIALS-integrated
// solution of the same problems implements the same interface, so that a study can take
// either as its reference.
#pragma once

#include <string>
#include <vector>

namespace reference_fem {

class StartupFlow {
 public:
  virtual ~StartupFlow() = default;
  // u(y, t) in m/s at heights y (m, from the lower plate, 0 <= y <= l) and time t >= 0 (s).
  virtual std::vector<double> velocity(const std::vector<double>& y, double t) const = 0;
  // U_ref: the scale errors are normalised by (v0 for Couette, U_max for Poiseuille), m/s.
  virtual double reference_velocity() const = 0;
  virtual std::string description() const = 0;
};

struct PlateFlowParameters {
  double gap = 0.0;                  // l, m
  double kinematic_viscosity = 0.0;  // nu, m^2/s
};

// Couette: lower plate at rest, upper plate moving at v0 from t = 0.
// u(y,t) = v0 y/l + sum_{n>=1} (2 v0 / (n pi)) (-1)^n sin(n pi y / l) exp(-nu n^2 pi^2 t / l^2)
class CouetteSeries : public StartupFlow {
 public:
  CouetteSeries(const PlateFlowParameters& parameters, double wall_velocity);
  std::vector<double> velocity(const std::vector<double>& y, double t) const override;
  double velocity(double y, double t) const;
  double reference_velocity() const override { return wall_velocity_; }
  std::string description() const override;
  // Terms summed at time t: until the next term's bound is below 1e-14 U_ref.
  long terms(double t) const;

 private:
  PlateFlowParameters parameters_;
  double wall_velocity_;
};

// Poiseuille: both plates at rest, body force F along x from t = 0; U_max = F l^2 / (8 nu).
// u(y,t) = F/(2 nu) y (l - y)
//          - sum_{n>=0} 4 F l^2 / (nu pi^3 (2n+1)^3) sin(pi y (2n+1) / l) exp(-(2n+1)^2 pi^2 nu t / l^2)
class PoiseuilleSeries : public StartupFlow {
 public:
  PoiseuilleSeries(const PlateFlowParameters& parameters, double body_force);
  std::vector<double> velocity(const std::vector<double>& y, double t) const override;
  double velocity(double y, double t) const;
  double reference_velocity() const override;
  std::string description() const override;
  long terms(double t) const;

 private:
  PlateFlowParameters parameters_;
  double body_force_;
};

}  // namespace reference_fem
