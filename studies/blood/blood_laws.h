// What blood is measured to do in glass tubes (docs/physics.md section 3, "Suspensions"): the
// in-vitro laws the suspension studies draw beside their 2D channels. D is the tube's diameter in
// um, H_D the discharge hematocrit.
#pragma once

namespace studies {

// Pries, Neuhaus & Gaehtgens 1992 (Am J Physiol 263:H1770), the relative apparent viscosity:
//   mu_0.45 = 220 exp(-1.3 D) + 3.2 - 2.44 exp(-0.06 D^0.645),
//   C = (0.8 + exp(-0.075 D)) (-1 + 1 / (1 + 1e-11 D^12)) + 1 / (1 + 1e-11 D^12),
//   mu_rel = 1 + (mu_0.45 - 1) ((1 - H_D)^C - 1) / ((1 - 0.45)^C - 1).
double pries_1992_relative_viscosity(double diameter_um, double discharge_hematocrit);

// Pries, Secomb, Gaehtgens & Gross 1990 (Am J Physiol 259:H1771), the Fåhræus effect:
//   H_T / H_D = H_D + (1 - H_D) (1 + 1.7 exp(-0.415 D) - 0.6 exp(-0.011 D)).
double pries_1990_tube_over_discharge(double diameter_um, double discharge_hematocrit);

}  // namespace studies
