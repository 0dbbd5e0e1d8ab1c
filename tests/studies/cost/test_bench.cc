// The study `bench` end to end: `rbc-study bench` measures every case it is asked for and
// writes its figures (throughput is reported, never asserted: timings come from benchmarks, not
// tests); and its bad inputs get exit code 2, a message that names them, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "studies/harness/memory.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

TEST(BenchStudy, MeasuresEveryCaseOnEveryThreadCountAndWritesItsFigures) {
  const std::string output = fresh_folder("bench");
  const Outcome o = rbc_study("bench --set scenes=channel,parachute_implicit --set particles=1000,4000 "
                              "--set thread_counts=1,2 --set thread_splits=measured,equal --set min_time=0.05 "
                              "--set repeats=3 --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  // (2 channel sizes + 1 parachute) x (1 thread, 2 threads split by their speeds and split
  // equally, the two independent copies)
  ASSERT_EQ(summary["measurements"].size(), 12u);
  for (const auto& m : summary["measurements"]) {
    const std::string what = m["scene"].get<std::string>() + " " + std::to_string(m["particles"].get<int>());
    EXPECT_EQ(m["particle_steps_per_s"].size(), 3u) << what;
    EXPECT_GT(m["steps"].get<int>(), 0) << what;
    EXPECT_GT(m["median_particle_steps_per_s"].get<double>(), 0.0) << what;
    EXPECT_GT(m["median_pair_interactions_per_s"].get<double>(), m["median_particle_steps_per_s"].get<double>())
        << what;  // every particle has dozens of neighbours
    if (m["threads"].get<int>() == 1) {
      EXPECT_DOUBLE_EQ(m["speedup_over_fewest_threads"].get<double>(), 1.0);
    }
    // The estimate that refuses scenes too large for the memory holds what a simulation takes:
    // above the particle arrays alone (36 numbers of 8 bytes per particle), below the estimate.
    const double particles = m["particles"].get<double>();
    const double resident = m["resident_bytes_per_particle"].get<double>() * particles;
    EXPECT_GT(resident, 36 * 8.0 * particles) << what;
    EXPECT_LT(resident, studies::simulation_bytes(particles, m["scene"] == "channel" ? studies::fluid_bytes_per_particle
                                                                                     : studies::cell_bytes_per_particle))
        << what;
  }
  // Every thread count and split of a case, and each of the two independent copies, steps the same
  // stretch of its run: the same steps, and in them the same pairs.
  for (std::size_t k = 0; k < summary["measurements"].size(); k += 4) {
    const auto &one = summary["measurements"][k], &two = summary["measurements"][k + 1],
               &two_equal = summary["measurements"][k + 2], &copies = summary["measurements"][k + 3];
    ASSERT_EQ(one["threads"].get<int>(), 1);
    ASSERT_EQ(two["threads"].get<int>(), 2);
    ASSERT_EQ(two_equal["threads"].get<int>(), 2);
    EXPECT_EQ(one["thread_split"], "none");
    EXPECT_EQ(two["thread_split"], "measured");
    EXPECT_EQ(two_equal["thread_split"], "equal");
    EXPECT_EQ(copies["thread_split"], "none");  // each copy runs on one thread
    ASSERT_EQ(one["independent_copies"].get<int>(), 0);
    ASSERT_EQ(two["independent_copies"].get<int>(), 0);
    ASSERT_EQ(two_equal["independent_copies"].get<int>(), 0);
    ASSERT_EQ(copies["independent_copies"].get<int>(), 2);
    for (const auto* m : {&two, &two_equal, &copies}) {
      EXPECT_EQ(one["steps"].get<std::uint64_t>(), (*m)["steps"].get<std::uint64_t>()) << k;
      EXPECT_EQ(one["pair_interactions"].get<std::uint64_t>(), (*m)["pair_interactions"].get<std::uint64_t>()) << k;
      // The speedup: the median over the repeats of each repeat's pair (3 repeats: the middle one).
      std::vector<double> ratios;
      for (std::size_t r = 0; r < 3; ++r)
        ratios.push_back((*m)["particle_steps_per_s"][r].get<double>() / one["particle_steps_per_s"][r].get<double>());
      std::sort(ratios.begin(), ratios.end());
      EXPECT_DOUBLE_EQ((*m)["speedup_over_fewest_threads"].get<double>(), ratios[1]) << k;
    }
  }
  // The channel's sizes: n x n fluid particles plus 3 wall rows on each side, n = sqrt(N).
  EXPECT_EQ(summary["measurements"][0]["particles"].get<int>(), 32 * 32 + 2 * 3 * 32);
  EXPECT_EQ(summary["measurements"][8]["particles"].get<int>(), 2065);  // the thesis's cell at 0.5 um
  ASSERT_EQ(summary["size_flatness"].size(), 2u);
  EXPECT_GE(summary["size_flatness"][0]["max_over_min"].get<double>(), 1.0);
  EXPECT_TRUE(fs::exists(output + "/tables/throughput.md"));
  EXPECT_TRUE(fs::exists(output + "/plots/bench.png")) << o.output;  // postprocess/plot_bench.py
}

// Against a baseline build (here the same binary, so that the test needs no second build): every
// case on every thread count measured by both builds `repeats` times, each a fresh run of that
// case alone, and the speedup the median of the alternations' ratios; the scratch runs removed.
TEST(BenchStudy, MeasuresEveryCaseBesideABaselineBuildAlternately) {
  const std::string output = fresh_folder("bench-baseline");
  const auto scratch_folders = [] {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
      n += e.path().filename().string().rfind("rbc-bench-", 0) == 0;
    return n;
  };
  const std::size_t scratch_before = scratch_folders();
  const Outcome o = rbc_study("bench --set scenes=channel,parachute --set particles=1000 --set thread_counts=1,2 "
                              "--set min_time=0.02 --set repeats=3 --set independent_copies=false --set baseline=" +
                              std::string(RBC_STUDY_EXECUTABLE) + " --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["baseline_comparison"].size(), 4u);  // 2 scenes x 2 thread counts
  EXPECT_EQ(summary["baseline"]["code_version"], summary["baseline"]["this_code_version"]);
  EXPECT_EQ(summary["baseline"]["code_version"], summary["provenance"]["code_version"]);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& c = summary["baseline_comparison"][k];
    EXPECT_EQ(c["scene"], summary["measurements"][k]["scene"]) << k;  // the same case
    EXPECT_EQ(c["particles"], summary["measurements"][k]["particles"]) << k;
    EXPECT_EQ(c["threads"].get<int>(), k % 2 == 0 ? 1 : 2) << k;
    ASSERT_EQ(c["this_build_particle_steps_per_s"].size(), 3u);
    ASSERT_EQ(c["baseline_particle_steps_per_s"].size(), 3u);
    std::vector<double> ratios;
    for (std::size_t r = 0; r < 3; ++r) {
      const double mine = c["this_build_particle_steps_per_s"][r].get<double>();
      const double theirs = c["baseline_particle_steps_per_s"][r].get<double>();
      EXPECT_GT(mine, 0.0);
      EXPECT_GT(theirs, 0.0);
      ratios.push_back(mine / theirs);
    }
    std::sort(ratios.begin(), ratios.end());
    EXPECT_DOUBLE_EQ(c["speedup"].get<double>(), ratios[1]) << k;
  }
  EXPECT_TRUE(fs::exists(output + "/tables/baseline.md"));
  EXPECT_EQ(scratch_folders(), scratch_before);
}

const std::string parachute = "run parachute --quick ";

INSTANTIATE_TEST_SUITE_P(
    Bench, RefusedInput,
    ::testing::Values(
        BadInput{"implicit viscosity with the strain-rate form",
                 "run poiseuille-convergence --quick --set viscous_integration=crank_nicolson --set viscosity_form=strain_rate",
                 {"'viscous_integration'", "crank_nicolson", "viscosity_form = morris", "strain_rate"}},
        BadInput{"unknown viscous integration", parachute + "--set viscous_integration=implicit",
                 {"'viscous_integration'", "explicit, crank_nicolson, backward_euler"}},
        BadInput{"membrane factor above 1 with explicit viscosity", parachute + "--set viscous_integration=explicit --set membrane_time_step_factor=2",
                 {"'membrane_time_step_factor'", "'2'", "implicit viscosity", "<= 1"}},
        BadInput{"membrane factor above 4",
                 parachute + "--set viscous_integration=crank_nicolson --set membrane_time_step_factor=5",
                 {"'membrane_time_step_factor'", "<= 4"}},
        BadInput{"zero tolerance", parachute + "--set implicit_viscosity_tolerance=0",
                 {"'implicit_viscosity_tolerance'", "> 0"}},
        BadInput{"Riemann density diffusion without a continuity density",
                 "run poiseuille-convergence --quick --set riemann_dissipation=density",
                 {"'riemann_dissipation'", "'density'",
                  "density_form = continuity or number_density_continuity, or time_stepping = dual", "summation"}},
        BadInput{"unknown Riemann dissipation", "run poiseuille-convergence --quick --set riemann_dissipation=roe",
                 {"'riemann_dissipation'", "none, density, full"}},
        BadInput{"unknown bench scene", "bench --quick --set scenes=channel,cube",
                 {"'scenes'", "'cube'", "channel, parachute, parachute_implicit"}},
        BadInput{"bench particle count too small", "bench --quick --set particles=10",
                 {"'particles'", "100"}},
        BadInput{"bench thread count zero", "bench --quick --set thread_counts=0,2", {"'thread_counts'"}},
        BadInput{"unknown bench thread split", "bench --quick --set thread_splits=measured,dynamic",
                 {"'thread_splits'", "'dynamic'", "measured, equal"}},
        BadInput{"bench thread split twice", "bench --quick --set thread_splits=equal,measured,equal",
                 {"'thread_splits'", "'equal' twice"}},
        BadInput{"bench baseline not a binary", "bench --quick --set baseline=/nonexistent/rbc-study",
                 {"'baseline'", "'/nonexistent/rbc-study'", "not an executable file", "or none"}}),
    bad_input_name);

}  // namespace

#include "tests/benchmarks/poiseuille_square_scene.h"
#include "studies/scenes/startup_scene.h"

namespace {

// The scene of the policy-cost benchmark (tests/benchmarks/policy_cost.cc, built without the
// studies) is the studies' square Poiseuille scene: the same particles and the same physics.
TEST(PolicyCostBenchmark, SceneIsTheStudiesSquarePoiseuilleScene) {
  studies::ParameterSet p;
  studies::declare_startup_scene_parameters(p, studies::StartupFlowKind::poiseuille);
  const studies::StartupScene studies_scene =
      studies::make_square_startup_scene(studies::StartupFlowKind::poiseuille, 40 * 40, p);
  const sph_benchmark::Scene bench = sph_benchmark::poiseuille_square_scene(40);
  const sph::Particles &a = studies_scene.fill.particles, &b = bench.fill.particles;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.m, b.m);
  EXPECT_EQ(a.mu, b.mu);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.wall_depth, b.wall_depth);
  const sph::Domain &da = studies_scene.fill.domain, &db = bench.fill.domain;
  EXPECT_EQ(da.period_x, db.period_x);
  EXPECT_EQ(da.y_min, db.y_min);
  EXPECT_EQ(da.y_max, db.y_max);
  const sph::Physics &s = studies_scene.physics, &q = bench.physics;
  EXPECT_EQ(s.kernel, q.kernel);
  EXPECT_EQ(s.smoothing_length, q.smoothing_length);
  EXPECT_EQ(s.density, q.density);
  EXPECT_EQ(s.viscosity, q.viscosity);
  EXPECT_EQ(s.wall_model, q.wall_model);
  EXPECT_EQ(s.equation_of_state, q.equation_of_state);
  EXPECT_EQ(s.sound_speed, q.sound_speed);
  EXPECT_EQ(s.reference_density, q.reference_density);
  EXPECT_EQ(s.background_pressure, q.background_pressure);
  EXPECT_EQ(s.body_force.x, q.body_force.x);
  EXPECT_EQ(s.body_force.amplitude, q.body_force.amplitude);
  EXPECT_DOUBLE_EQ(s.speed_limit, q.speed_limit);
  EXPECT_EQ(s.viscous_regularisation, q.viscous_regularisation);
  EXPECT_EQ(s.morris_beta_max, q.morris_beta_max);
  EXPECT_EQ(s.xsph_epsilon, q.xsph_epsilon);
  EXPECT_EQ(s.viscous_integration, q.viscous_integration);
  EXPECT_EQ(s.time_step_factor, q.time_step_factor);
  EXPECT_EQ(s.forced_time_step, q.forced_time_step);
  EXPECT_EQ(s.neighbour_skin, q.neighbour_skin);
  EXPECT_EQ(s.reorder_interval, q.reorder_interval);
  EXPECT_EQ(s.shifting_coefficient, q.shifting_coefficient);
  EXPECT_EQ(s.shifting_scale, q.shifting_scale);
  EXPECT_EQ(s.kernel_correction, q.kernel_correction);
  EXPECT_EQ(s.time_stepping, q.time_stepping);
  EXPECT_EQ(s.riemann_dissipation, q.riemann_dissipation);
}

}  // namespace
