#include "physics.h"

#include <algorithm>
#include <limits>

#include "choice_names.h"

namespace sph {

namespace {
// Every value of each choice, once: the names the parameter files offer and the readers accept.
constexpr DensityForm density_forms[] = {DensityForm::summation, DensityForm::number_density,
                                         DensityForm::normalised_summation, DensityForm::continuity,
                                         DensityForm::number_density_continuity};
constexpr ViscosityForm viscosity_forms[] = {ViscosityForm::morris, ViscosityForm::strain_rate};
constexpr WallModel wall_models[] = {WallModel::dummy, WallModel::morris, WallModel::adami};
constexpr EquationOfState equations_of_state[] = {EquationOfState::relative, EquationOfState::absolute};
constexpr InterfaceViscosity interface_viscosities[] = {InterfaceViscosity::harmonic, InterfaceViscosity::arithmetic};
constexpr ViscousIntegration viscous_integrations[] = {
    ViscousIntegration::explicit_step, ViscousIntegration::crank_nicolson, ViscousIntegration::backward_euler};
constexpr TimeStepping time_steppings[] = {TimeStepping::single, TimeStepping::dual};
constexpr RiemannDissipation riemann_dissipations[] = {RiemannDissipation::none, RiemannDissipation::density,
                                                       RiemannDissipation::full};
constexpr ShiftingScale shifting_scales[] = {ShiftingScale::uniform, ShiftingScale::speed};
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

DensityForm density_form_from_string(const std::string& s) { return value_named(s, density_forms); }
ViscosityForm viscosity_form_from_string(const std::string& s) { return value_named(s, viscosity_forms); }
WallModel wall_model_from_string(const std::string& s) { return value_named(s, wall_models); }
EquationOfState equation_of_state_from_string(const std::string& s) { return value_named(s, equations_of_state); }

std::string to_string(ViscousIntegration v) {
  switch (v) {
    case ViscousIntegration::explicit_step: return "explicit";
    case ViscousIntegration::crank_nicolson: return "crank_nicolson";
    case ViscousIntegration::backward_euler: return "backward_euler";
  }
  return "unknown";
}

ViscousIntegration viscous_integration_from_string(const std::string& s) { return value_named(s, viscous_integrations); }

std::string to_string(TimeStepping t) { return t == TimeStepping::dual ? "dual" : "single"; }

TimeStepping time_stepping_from_string(const std::string& s) { return value_named(s, time_steppings); }

std::string to_string(RiemannDissipation d) {
  return d == RiemannDissipation::none ? "none" : d == RiemannDissipation::density ? "density" : "full";
}

RiemannDissipation riemann_dissipation_from_string(const std::string& s) { return value_named(s, riemann_dissipations); }

std::string to_string(ShiftingScale s) { return s == ShiftingScale::speed ? "speed" : "uniform"; }

ShiftingScale shifting_scale_from_string(const std::string& s) { return value_named(s, shifting_scales); }

InterfaceViscosity interface_viscosity_from_string(const std::string& s) { return value_named(s, interface_viscosities); }

std::vector<std::string> density_form_names() { return names_of(density_forms); }
std::vector<std::string> viscosity_form_names() { return names_of(viscosity_forms); }
std::vector<std::string> wall_model_names() { return names_of(wall_models); }
std::vector<std::string> equation_of_state_names() { return names_of(equations_of_state); }
std::vector<std::string> interface_viscosity_names() { return names_of(interface_viscosities); }
std::vector<std::string> viscous_integration_names() { return names_of(viscous_integrations); }
std::vector<std::string> time_stepping_names() { return names_of(time_steppings); }
std::vector<std::string> riemann_dissipation_names() { return names_of(riemann_dissipations); }
std::vector<std::string> shifting_scale_names() { return names_of(shifting_scales); }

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
