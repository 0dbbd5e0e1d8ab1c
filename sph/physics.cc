#include "physics.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sph {

namespace {
template <class E, std::size_t N>
E from_string(const std::string& name, const E (&values)[N]) {
  std::string allowed;
  for (E v : values) {
    if (name == to_string(v)) return v;
    allowed += (allowed.empty() ? "" : ", ") + to_string(v);
  }
  throw std::invalid_argument("allowed: " + allowed);
}
}  // namespace

std::string to_string(DensityForm f) {
  switch (f) {
    case DensityForm::summation: return "summation";
    case DensityForm::number_density: return "number_density";
    case DensityForm::normalised_summation: return "normalised_summation";
    case DensityForm::continuity: return "continuity";
    case DensityForm::number_density_continuity: return "number_density_continuity";
  }
  return "unknown";
}
std::string to_string(ViscosityForm f) {
  switch (f) {
    case ViscosityForm::morris: return "morris";
    case ViscosityForm::strain_rate: return "strain_rate";
  }
  return "unknown";
}
std::string to_string(WallModel w) {
  switch (w) {
    case WallModel::dummy: return "dummy";
    case WallModel::morris: return "morris";
    case WallModel::adami: return "adami";
  }
  return "unknown";
}
std::string to_string(EquationOfState e) {
  switch (e) {
    case EquationOfState::absolute: return "absolute";
    case EquationOfState::relative: return "relative";
  }
  return "unknown";
}
std::string to_string(InterfaceViscosity v) {
  switch (v) {
    case InterfaceViscosity::arithmetic: return "arithmetic";
    case InterfaceViscosity::harmonic: return "harmonic";
  }
  return "unknown";
}

DensityForm density_form_from_string(const std::string& s) {
  const DensityForm all[] = {DensityForm::summation, DensityForm::number_density,
                             DensityForm::normalised_summation, DensityForm::continuity,
                             DensityForm::number_density_continuity};
  return from_string(s, all);
}
ViscosityForm viscosity_form_from_string(const std::string& s) {
  const ViscosityForm all[] = {ViscosityForm::morris, ViscosityForm::strain_rate};
  return from_string(s, all);
}
WallModel wall_model_from_string(const std::string& s) {
  const WallModel all[] = {WallModel::dummy, WallModel::morris, WallModel::adami};
  return from_string(s, all);
}
EquationOfState equation_of_state_from_string(const std::string& s) {
  const EquationOfState all[] = {EquationOfState::absolute, EquationOfState::relative};
  return from_string(s, all);
}

std::string to_string(ViscousIntegration v) {
  switch (v) {
    case ViscousIntegration::explicit_step: return "explicit";
    case ViscousIntegration::crank_nicolson: return "crank_nicolson";
    case ViscousIntegration::backward_euler: return "backward_euler";
  }
  return "unknown";
}

ViscousIntegration viscous_integration_from_string(const std::string& s) {
  const ViscousIntegration all[] = {ViscousIntegration::explicit_step, ViscousIntegration::crank_nicolson,
                                    ViscousIntegration::backward_euler};
  return from_string(s, all);
}

std::string to_string(TimeStepping t) { return t == TimeStepping::dual ? "dual" : "single"; }

TimeStepping time_stepping_from_string(const std::string& s) {
  const TimeStepping all[] = {TimeStepping::single, TimeStepping::dual};
  return from_string(s, all);
}

std::string to_string(RiemannDissipation d) {
  return d == RiemannDissipation::none ? "none" : d == RiemannDissipation::density ? "density" : "full";
}

RiemannDissipation riemann_dissipation_from_string(const std::string& s) {
  const RiemannDissipation all[] = {RiemannDissipation::none, RiemannDissipation::density, RiemannDissipation::full};
  return from_string(s, all);
}

InterfaceViscosity interface_viscosity_from_string(const std::string& s) {
  const InterfaceViscosity all[] = {InterfaceViscosity::arithmetic, InterfaceViscosity::harmonic};
  return from_string(s, all);
}

TimeStepBounds time_step_bounds(double h, double c, double nu_max, double a_max, double membrane_mass,
                                double membrane_stiffness) {
  const double infinity = std::numeric_limits<double>::infinity();
  TimeStepBounds b;
  b.acoustic = c > 0.0 ? 0.25 * h / c : infinity;
  b.viscous = nu_max > 0.0 ? 0.125 * h * h / nu_max : infinity;
  b.acceleration = a_max > 0.0 ? 0.25 * std::sqrt(h / a_max) : infinity;
  b.membrane = membrane_stiffness > 0.0 ? 0.5 * std::sqrt(membrane_mass / membrane_stiffness) : infinity;
  return b;
}

}  // namespace sph
