// Scheme choices of the SPH core, each against a reference the code does not produce: the
// start-up series (Morris, Fox & Zhu 1997) on SPHinXsys's 2D Poiseuille case and on the quick
// Poiseuille ladder, through the study a user runs. The study's own checks are set to the test's
// bounds, so the run's verdict is the test.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

// SPHinXsys's Poiseuille case (width 1, nu 0.1, c 15, Re 15, Wendland C2 at h = 1.3 dx, Adami walls,
// dual time stepping, the kernel correction, its uniform shifting and number-density masses) at 20
// across, on a period of one width, to two viscous times (t = 20: steady to the error's digits shown).
const std::string sphinxsys_poiseuille =
    "run poiseuille-convergence --no-plots --threads 1 --set resolutions=20 --set times=20 "
    "--set channel_width=1 --set channel_length=1 --set kinematic_viscosity=0.1 --set density=1 "
    "--set sound_speed=15 --set body_force=1.2 --set kernel=wendland_c2 --set smoothing_ratio=1.3 "
    "--set wall_model=adami --set equation_of_state=relative --set snapshots=false "
    "--set kernel_correction=true --set shifting_coefficient=0.2 --set shifting_scale=uniform "
    "--set particle_mass=number_density "
    "--set time_step_factor=2.2 --set time_stepping=dual ";

double steady_l2(const std::string& settings, const std::string& name, double bound) {
  const std::string output = fresh_folder(name);
  const std::string b = std::to_string(bound);
  const Outcome o = rbc_study(sphinxsys_poiseuille + settings + " --set check.L2=" + b + " --set check.L2_developed=" +
                              b + " --output " + output);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  return summary["runs"][0]["errors"].back()["L2"].get<double>();
}

// The low-dissipation Riemann solver's pair pressure (Zhang, Hu & Adams 2017), 1/2 rho0 w min(3 w, c)
// as published: L2 5.4e-3 of U_ref against the series, where the same run without it gives 5.7e-3
// and with the dissipation doubled 1.5e-2. The bound, 8e-3, is 1.5 times the measured value and
// half the doubled one's (SPHinXsys publishes 6.5e-3 on its 6 x 1 channel).
TEST(SchemeChoices, FullRiemannDissipationAsPublishedOnSphinxsysPoiseuille) {
  const double l2 = steady_l2("--set riemann_dissipation=full", "riemann_full", 8e-3);
  EXPECT_LT(l2, 8e-3);
  EXPECT_GT(l2, 1e-3);  // a resolution-limited error, not an exact one
}

// The choices whose error is first order on the Poiseuille start-up (the quick ladder, 10 and 20
// across, t = 0.0225 and 0.225 s): the dummy walls hold no-slip at the wall particles, not at the
// wall line (measured L2 at 20 across 1.27e-2 and 7.86e-2, Linf up to 9.6e-2, order 0.82 and
// 0.98), and the strain-rate viscosity with Morris's walls (1.73e-2 and 8.80e-2, Linf up to 0.141,
// orders 0.91 and 0.93). The bounds: twice the measured errors, and at least first order less the
// pre-asymptotic margin (0.7); a slip that does not shrink with dx, or a factor error in the wall
// layer, breaks them.
struct FirstOrderChoice {
  const char* name;
  std::string settings;
  double l2[2], linf;  // measured at 20 across, at the two times; the largest Linf
};

class FirstOrderChoices : public ::testing::TestWithParam<FirstOrderChoice> {};

void PrintTo(const FirstOrderChoice& c, std::ostream* os) { *os << c.name; }

TEST_P(FirstOrderChoices, ConvergeAtFirstOrderWithinTwiceTheirMeasuredError) {
  const FirstOrderChoice& c = GetParam();
  const std::string output = fresh_folder(std::string("first_order_") + c.name);
  const Outcome o = rbc_study("run poiseuille-convergence --quick --no-plots --threads 1 --set snapshots=false " +
                              c.settings + " --set check.L2=" + std::to_string(2.0 * c.l2[1]) +
                              " --set check.L2_developed=" + std::to_string(2.0 * c.l2[1]) +
                              " --set check.Linf=" + std::to_string(2.0 * c.linf) +
                              " --set check.L2_order=0.7 --output " + output);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& finest = summary["runs"].back();
  ASSERT_EQ(finest["resolution"].get<int>(), 20);
  for (int t = 0; t < 2; ++t) EXPECT_LT(finest["errors"][t]["L2"].get<double>(), 2.0 * c.l2[t]) << c.name << ", time " << t;
}

INSTANTIATE_TEST_SUITE_P(
    OnThePoiseuilleStartup, FirstOrderChoices,
    ::testing::Values(FirstOrderChoice{"dummy_walls", "--set wall_model=dummy", {1.267e-2, 7.855e-2}, 9.605e-2},
                      FirstOrderChoice{"strain_rate_viscosity_with_morris_walls", "--set viscosity_form=strain_rate",
                                       {1.728e-2, 8.800e-2}, 1.409e-1}),
    [](const ::testing::TestParamInfo<FirstOrderChoice>& info) { return std::string(info.param.name); });

}  // namespace
