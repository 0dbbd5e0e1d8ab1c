#include "kernels.h"

#include "choice_names.h"

namespace sph {

std::string to_string(KernelType type) {
  switch (type) {
    case KernelType::cubic_spline: return "cubic_spline";
    case KernelType::quintic_spline: return "quintic_spline";
    case KernelType::wendland_c2: return "wendland_c2";
  }
  return "unknown";
}

namespace {
constexpr KernelType kernel_types[] = {KernelType::cubic_spline, KernelType::quintic_spline, KernelType::wendland_c2};
}

KernelType kernel_type_from_string(const std::string& name) { return value_named(name, kernel_types); }
std::vector<std::string> kernel_type_names() { return names_of(kernel_types); }

double support_factor(KernelType type) {
  switch (type) {
    case KernelType::cubic_spline: return CubicSpline::support_factor;
    case KernelType::quintic_spline: return QuinticSpline::support_factor;
    case KernelType::wendland_c2: return WendlandC2::support_factor;
  }
  return 0.0;
}

}  // namespace sph
