// The startup flows between parallel plates with driving that has no series solution
// (docs/physics.md section 2): a body force F(t) and plate velocities v(t) that may pulsate, and
// several fluid layers of different density and viscosity. One description of such a problem,
// read by the SUNDIALS-integrated solution, by its exact long-time solution and by the studies.
//
// The problem, per unit depth, 0 < y < l, the fluid at rest at t = 0:
//   rho(y) u_t = (mu(y) u_y)_y + rho(y) F(t),   u(0, t) = v_lower(t),  u(l, t) = v_upper(t),
// with u and mu u_y continuous across the interfaces between layers.
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace reference_fem {

// s(t) = mean (1 + pulsation sin(angular_frequency t)) for t > 0, zero before: switched on at
// t = 0 (an impulsive start), then pulsating (docs/physics.md: F(t) = F0 (1 + a sin(omega t))).
struct PulsatileSignal {
  double mean = 0.0;
  double pulsation = 0.0;          // a, relative amplitude
  double angular_frequency = 0.0;  // omega, rad/s

  double value(double t) const;
  double derivative(double t) const;  // for t > 0
  bool is_constant() const { return pulsation == 0.0 || angular_frequency == 0.0; }
};

struct FluidLayer {
  double thickness = 0.0;          // m
  double density = 0.0;            // kg/m^3
  double dynamic_viscosity = 0.0;  // Pa s
};

struct StartupProblem {
  std::vector<FluidLayer> layers;  // from the lower plate up
  PulsatileSignal body_force;      // F(t), m/s^2, along the plates
  PulsatileSignal lower_wall_velocity, upper_wall_velocity;  // m/s

  // Single-fluid problems of docs/physics.md section 2.
  static StartupProblem couette(double gap, double density, double kinematic_viscosity, double wall_velocity);
  static StartupProblem poiseuille(double gap, double density, double kinematic_viscosity, double body_force);

  double gap() const;
  // U_ref: the largest |u| of the steady flow under the mean driving (v0 for Couette, U_max for
  // Poiseuille), the scale every error of these flows is normalised by.
  double reference_velocity() const;
  // l^2 / nu with nu the largest kinematic viscosity of the layers: the unit of the comparison
  // times of docs/physics.md (1 s for the thesis's flows).
  double viscous_time() const;
  // Throws std::invalid_argument naming the first bad value.
  void check() const;
  std::string description() const;
};

// The exact long-time solution of a StartupProblem: once the start-up transient has decayed, u
// is the steady flow under the mean driving plus the periodic response to the pulsation,
//   u_inf(y, t) = u_s(y) + Im[A(y) exp(i omega t)]   (Stokes' second problem in a channel),
// with u_s piecewise quadratic and A a sum of exp(+-kappa y), kappa = sqrt(i omega rho / mu), in
// each layer; both from the interface conditions (continuity of u and mu u_y). The body force
// and the plates must pulsate at one frequency (or not at all; the constructor refuses
// otherwise). The start-up transient decays like exp(-t / t_1), t_1 <= l^2 / (pi^2 nu_min).
class TimePeriodicSolution {
 public:
  explicit TimePeriodicSolution(const StartupProblem& problem);
  double velocity(double y, double t) const;
  double steady_velocity(double y) const;
  double steady_maximum() const;  // max |u_s| over the gap

 private:
  struct LayerCoefficients {
    double y0 = 0.0, y1 = 0.0;                           // lower and upper edge of the layer
    double quadratic = 0.0, slope = 0.0, offset = 0.0;  // u_s = q (y-y0)^2 + s (y-y0) + o
    // A = P + C+ exp(kappa (y - y1)) + C- exp(-kappa (y - y0)): both exponentials <= 1 inside.
    std::complex<double> kappa, plus, minus, particular;
  };
  const LayerCoefficients& layer_at(double y) const;
  std::vector<LayerCoefficients> layers_;
  double angular_frequency_ = 0.0;
};

}  // namespace reference_fem
