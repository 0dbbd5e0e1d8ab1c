// The physics choices (sph/physics.h, kernels.h, membrane.h): every name a parameter file may give
// is read back as the value it names, the names are distinct, and an unknown name is refused with
// the list of the allowed ones, in the order the parameter files offer them.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/kernels.h"
#include "sph/membrane.h"
#include "sph/physics.h"

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// names: the choice's list; read: name -> value -> name again.
template <class Read>
void expect_names_round_trip(const std::vector<std::string>& names, Read read) {
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << joined(names);
  for (const std::string& n : names) EXPECT_EQ(sph::to_string(read(n)), n);
  try {
    read("no_such_choice");
    ADD_FAILURE() << "an unknown name was accepted among " << joined(names);
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "allowed: " + joined(names));
  }
}

TEST(PhysicsChoices, EveryNameIsReadBackAndUnknownNamesListTheAllowedOnes) {
  expect_names_round_trip(sph::kernel_type_names(), sph::kernel_type_from_string);
  expect_names_round_trip(sph::density_form_names(), sph::density_form_from_string);
  expect_names_round_trip(sph::viscosity_form_names(), sph::viscosity_form_from_string);
  expect_names_round_trip(sph::wall_model_names(), sph::wall_model_from_string);
  expect_names_round_trip(sph::equation_of_state_names(), sph::equation_of_state_from_string);
  expect_names_round_trip(sph::interface_viscosity_names(), sph::interface_viscosity_from_string);
  expect_names_round_trip(sph::viscous_integration_names(), sph::viscous_integration_from_string);
  expect_names_round_trip(sph::time_stepping_names(), sph::time_stepping_from_string);
  expect_names_round_trip(sph::riemann_dissipation_names(), sph::riemann_dissipation_from_string);
  expect_names_round_trip(sph::spring_law_names(), sph::spring_law_from_string);
}

TEST(PhysicsChoices, OfferEveryDensityFormWallModelAndKernel) {
  // docs/physics.md section 1's density forms and wall models, and the kernels of the thesis and after.
  EXPECT_EQ(sph::density_form_names(), (std::vector<std::string>{"summation", "number_density", "normalised_summation",
                                                                  "continuity", "number_density_continuity"}));
  EXPECT_EQ(sph::wall_model_names(), (std::vector<std::string>{"dummy", "morris", "adami"}));
  EXPECT_EQ(sph::kernel_type_names(), (std::vector<std::string>{"cubic_spline", "quintic_spline", "wendland_c2"}));
}

}  // namespace
