// Smoothing kernels in 2D (docs/physics.md section 1). Each kernel is a small value type built from the
// smoothing length h; the step loop is instantiated per kernel so that value() and derivative()
// inline into the pair loops.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lanes.h"

namespace sph {

enum class KernelType { cubic_spline, quintic_spline, wendland_c2 };

std::string to_string(KernelType);
// Throws std::invalid_argument naming the allowed values.
KernelType kernel_type_from_string(const std::string&);
std::vector<std::string> kernel_type_names();  // every kernel's name, in the parameter files' order

// Cubic B-spline, thesis eq. 3.39 (Monaghan & Lattanzio 1985), support 2h. The thesis writes it as
// 15 / (7 pi h^2) (2/3 - q^2 + q^3/2); this is the same kernel as 10 / (7 pi h^2) (1 - 3/2 q^2 + 3/4 q^3).
struct CubicSpline {
  static constexpr double support_factor = 2.0;
  explicit CubicSpline(double h)
      : h(h), inv_h(1.0 / h), alpha(10.0 / (7.0 * M_PI * h * h)) {}

  double radius() const { return support_factor * h; }

  double value(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double s = 2.0 - q;
      return alpha * 0.25 * s * s * s;
    }
    return 0.0;
  }
  // dW/dr.
  double derivative(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return alpha * inv_h * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double s = 2.0 - q;
      return -alpha * inv_h * 0.75 * s * s;
    }
    return 0.0;
  }
  // The same in SIMD lanes.
  [[gnu::always_inline]] Lanes value(Lanes r) const {
    const Lanes q = r * inv_h, s = 2.0 - q;
    Lanes w = alpha * 0.25 * s * s * s;
    where(q < 1.0, w) = alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    where(!(q < 2.0), w) = 0.0;
    return w;
  }
  [[gnu::always_inline]] Lanes derivative(Lanes r) const {
    const Lanes q = r * inv_h, s = 2.0 - q;
    Lanes dw = -alpha * inv_h * 0.75 * s * s;
    where(q < 1.0, dw) = alpha * inv_h * (-3.0 * q + 2.25 * q * q);
    where(!(q < 2.0), dw) = 0.0;
    return dw;
  }

  double h, inv_h, alpha;
};

// Quintic spline (Morris, Fox & Zhu 1997), thesis eq. 3.40: alpha = 7 / (478 pi h^2),
// support 3h.
struct QuinticSpline {
  static constexpr double support_factor = 3.0;
  explicit QuinticSpline(double h)
      : h(h), inv_h(1.0 / h), alpha(7.0 / (478.0 * M_PI * h * h)) {}

  double radius() const { return support_factor * h; }

  // W = alpha [(3-q)_+^5 - 6 (2-q)_+^5 + 15 (1-q)_+^5], (s)_+ = max(s, 0): written without branches,
  // since in a disordered flow whether a neighbour is nearer than h or 2h is a coin toss that a
  // branch would mispredict (a term past its range adds exactly 0, so the values are those of the
  // piecewise form to the last bit).
  double value(double r) const {
    const double q = r * inv_h;
    return alpha * (pow5(positive(3.0 - q)) - 6.0 * pow5(positive(2.0 - q)) + 15.0 * pow5(positive(1.0 - q)));
  }
  double derivative(double r) const {
    const double q = r * inv_h;
    return alpha * inv_h * (-5.0 * pow4(positive(3.0 - q)) + 30.0 * pow4(positive(2.0 - q)) - 75.0 * pow4(positive(1.0 - q)));
  }

  // The same in SIMD lanes.
  [[gnu::always_inline]] Lanes value(Lanes r) const {
    const Lanes q = r * inv_h;
    return alpha * (pow5(positive(3.0 - q)) - 6.0 * pow5(positive(2.0 - q)) + 15.0 * pow5(positive(1.0 - q)));
  }
  [[gnu::always_inline]] Lanes derivative(Lanes r) const {
    const Lanes q = r * inv_h;
    return alpha * inv_h * (-5.0 * pow4(positive(3.0 - q)) + 30.0 * pow4(positive(2.0 - q)) - 75.0 * pow4(positive(1.0 - q)));
  }

  double h, inv_h, alpha;

 private:
  static double positive(double s) { return s > 0.0 ? s : 0.0; }
  [[gnu::always_inline]] static Lanes positive(Lanes s) {
    where(!(s > 0.0), s) = 0.0;  // as the scalar's select (stdx::max is not inlined by GCC 12)
    return s;
  }
  template <class T>
  static T pow4(T s) { const T s2 = s * s; return s2 * s2; }
  template <class T>
  static T pow5(T s) { return pow4(s) * s; }
};

// Wendland C2 (Wendland 1995; Dehnen & Aly 2012 for its immunity to the pairing instability):
// W = alpha (1 - q/2)^4 (1 + 2q), alpha = 7 / (4 pi h^2), support 2h.
struct WendlandC2 {
  static constexpr double support_factor = 2.0;
  explicit WendlandC2(double h)
      : h(h), inv_h(1.0 / h), alpha(7.0 / (4.0 * M_PI * h * h)) {}

  double radius() const { return support_factor * h; }

  double value(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    const double s2 = s * s;
    return alpha * s2 * s2 * (1.0 + 2.0 * q);
  }
  // d/dq [(1 - q/2)^4 (1 + 2q)] = -5 q (1 - q/2)^3.
  double derivative(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * alpha * inv_h * q * s * s * s;
  }
  // The same in SIMD lanes.
  [[gnu::always_inline]] Lanes value(Lanes r) const {
    const Lanes q = r * inv_h, s = 1.0 - 0.5 * q, s2 = s * s;
    Lanes w = alpha * s2 * s2 * (1.0 + 2.0 * q);
    where(q >= 2.0, w) = 0.0;
    return w;
  }
  [[gnu::always_inline]] Lanes derivative(Lanes r) const {
    const Lanes q = r * inv_h, s = 1.0 - 0.5 * q;
    Lanes dw = -5.0 * alpha * inv_h * q * s * s * s;
    where(q >= 2.0, dw) = 0.0;
    return dw;
  }

  double h, inv_h, alpha;
};

// Support radius (kappa h) of a kernel type, for scene set-up and input checks.
double support_factor(KernelType);

// Calls f with the kernel of that type and smoothing length (for set-up and post-processing code
// that chooses the kernel at run time; the step loop is instantiated per kernel instead).
template <class F>
decltype(auto) with_kernel(KernelType type, double h, F&& f) {
  switch (type) {
    case KernelType::cubic_spline: return f(CubicSpline(h));
    case KernelType::quintic_spline: return f(QuinticSpline(h));
    case KernelType::wendland_c2: break;
  }
  return f(WendlandC2(h));
}

}  // namespace sph
