// The in-vitro laws of blood in tubes (studies/blood/blood_laws.h) give their published values.
#include <gtest/gtest.h>

#include "studies/blood/blood_laws.h"

namespace {

TEST(BloodLaws, InVitroLawsGiveTheirPublishedValues) {
  // Pries et al. 1992 at H_D = 0.45: 1.47 (5 um), 1.33 (10 um), 1.59 (20 um); 1 without cells.
  EXPECT_NEAR(studies::pries_1992_relative_viscosity(5.0, 0.45), 1.47, 0.005);
  EXPECT_NEAR(studies::pries_1992_relative_viscosity(10.0, 0.45), 1.33, 0.005);
  EXPECT_NEAR(studies::pries_1992_relative_viscosity(20.0, 0.45), 1.59, 0.005);
  EXPECT_DOUBLE_EQ(studies::pries_1992_relative_viscosity(20.0, 0.0), 1.0);
  EXPECT_GT(studies::pries_1992_relative_viscosity(20.0, 0.3), studies::pries_1992_relative_viscosity(20.0, 0.1));
  // Pries et al. 1990 at 10 um: 0.54, 0.59, 0.72 at H_D = 0.1, 0.2, 0.45.
  EXPECT_NEAR(studies::pries_1990_tube_over_discharge(10.0, 0.1), 0.54, 0.005);
  EXPECT_NEAR(studies::pries_1990_tube_over_discharge(10.0, 0.2), 0.59, 0.005);
  EXPECT_NEAR(studies::pries_1990_tube_over_discharge(10.0, 0.45), 0.72, 0.005);
}

}  // namespace
