#include "kernels.h"

#include <stdexcept>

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

KernelType kernel_type_from_string(const std::string& name) {
  for (KernelType t : kernel_types)
    if (name == to_string(t)) return t;
  std::string allowed;
  for (const std::string& n : kernel_type_names()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("allowed: " + allowed);
}

std::vector<std::string> kernel_type_names() {
  std::vector<std::string> list;
  for (KernelType t : kernel_types) list.push_back(to_string(t));
  return list;
}

double support_factor(KernelType type) {
  switch (type) {
    case KernelType::cubic_spline: return CubicSpline::support_factor;
    case KernelType::quintic_spline: return QuinticSpline::support_factor;
    case KernelType::wendland_c2: return WendlandC2::support_factor;
  }
  return 0.0;
}

}  // namespace sph
