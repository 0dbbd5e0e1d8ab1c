// The start-up studies over Reynolds numbers at their defaults, no numerical option set: the flow
// is set (a channel of width 1, nu = 0.1, density 1, the driving force or the plate's speed from
// Re = U_ref l / nu), and the numerics follow it (the sound speed from Mach 0.1, Poiseuille's
// equation of state from the lattice number Re l / dx). The steady profile at 20 across, two
// viscous times after the start, against the series (Morris, Fox & Zhu 1997).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "studies/harness/parameters.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

struct FlowAtReynolds {
  const char* name;
  const char* study;
  double reynolds;
};

void PrintTo(const FlowAtReynolds& f, std::ostream* os) { *os << f.name; }

class StartupNumerics : public ::testing::TestWithParam<FlowAtReynolds> {};

// Measured steady L2 / U_ref, Poiseuille: 2.9e-3 at Re 0.01 and 3.6e-3 at Re 0.1 (lattice numbers
// 0.2 and 2: p = c^2 rho, unshifted), 3.2e-3 at Re 1 and 10 and 3.4e-3 at Re 100 (20 to 2000: the
// relative equation of state, shifted by speed); Couette 1.8e-6 at Re 100 (a linear profile,
// which the scheme holds exactly). The bound, 6e-3: within twice the largest, the second-order
// steady error of the 20-across lattice; a locked lattice (p = c^2 rho at Re 100: 0.59, the flow a
// plug), a slipping wall or a shifting that mixes the flow exceeds it many times over.
TEST_P(StartupNumerics, HoldTheSteadyProfileWithinTwiceTheirMeasuredError) {
  const FlowAtReynolds& f = GetParam();
  const bool couette = std::string(f.study) == "couette-convergence";
  const double nu = 0.1, width = 1.0, viscous_time = width * width / nu;
  // U_ref = Re nu / l: the plate's speed (Couette), F l^2 / (8 nu) (Poiseuille).
  const double u_ref = f.reynolds * nu / width, force = 8.0 * nu * u_ref / (width * width);
  const std::string drive = couette ? "--set wall_velocity=" + studies::number(u_ref)
                                    : "--set body_force=" + studies::number(force);
  const std::string output = fresh_folder(std::string("reynolds_") + f.name);
  const Outcome o = rbc_study(std::string("run ") + f.study + " --no-plots --threads 1 --set resolutions=20 " +
                              "--set times=" + studies::number(2.0 * viscous_time) +
                              " --set channel_width=1 --set channel_length=1 --set kinematic_viscosity=0.1 " +
                              "--set density=1 --set snapshots=false " + drive +
                              " --set check.L2=6e-3 --set check.L2_developed=6e-3 --set check.Linf=1 --output " +
                              output);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const double l2 = summary["runs"][0]["errors"].back()["L2"].get<double>();
  EXPECT_LT(l2, 6e-3) << f.name;
}

INSTANTIATE_TEST_SUITE_P(
    FromStokesToInertialFlow, StartupNumerics,
    ::testing::Values(FlowAtReynolds{"poiseuille_re_0_01", "poiseuille-convergence", 0.01},
                      FlowAtReynolds{"poiseuille_re_0_1", "poiseuille-convergence", 0.1},
                      FlowAtReynolds{"poiseuille_re_1", "poiseuille-convergence", 1.0},
                      FlowAtReynolds{"poiseuille_re_10", "poiseuille-convergence", 10.0},
                      FlowAtReynolds{"poiseuille_re_100", "poiseuille-convergence", 100.0},
                      FlowAtReynolds{"couette_re_100", "couette-convergence", 100.0}),
    [](const ::testing::TestParamInfo<FlowAtReynolds>& info) { return std::string(info.param.name); });

}  // namespace
