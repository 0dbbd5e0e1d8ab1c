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

KernelType kernel_type_from_string(const std::string& name) {
  for (KernelType t : {KernelType::cubic_spline, KernelType::quintic_spline, KernelType::wendland_c2})
    if (name == to_string(t)) return t;
  throw std::invalid_argument("allowed: cubic_spline, quintic_spline, wendland_c2");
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
