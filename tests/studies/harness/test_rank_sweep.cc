// Study sweeps over MPI ranks (studies/harness/rank_sweep.h): how the runs are dealt out,
// and end to end that `mpirun -np 2 rbc-study run STUDY` writes what one rank writes: the same
// summary but for the wall times and the rank count, results.h5 dataset for dataset to the bit,
// the same files and every VTK file byte for byte; and that a run going unstable on one rank
// ends both with exit code 3.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"
#include "studies/harness/rank_sweep.h"

namespace {

namespace fs = std::filesystem;
using namespace rbc_study_test;

studies::RunContext on_rank(int rank, int ranks) {
  studies::RunContext context;
  context.rank = rank;
  context.ranks = ranks;
  return context;
}

TEST(RankSweep, DealsTheCostliestRunsFirstToTheLeastLoadedRank) {
  // Longest processing time first: 8 -> rank 0; 4 -> 1; 4 -> 1 (4 < 8); 2 -> 0 (8 = 8: the lower
  // rank); 1 -> 1 (9 < 10).
  const std::vector<double> cost = {1, 8, 2, 4, 4};
  const studies::RankSweep zero(cost, on_rank(0, 2)), one(cost, on_rank(1, 2));
  const std::vector<int> expected = {1, 0, 0, 1, 1};
  for (std::size_t k = 0; k < cost.size(); ++k) {
    EXPECT_EQ(zero.owner(k), expected[k]) << "run " << k;
    EXPECT_EQ(one.owner(k), expected[k]) << "run " << k << ": every rank deals alike";
    EXPECT_NE(zero.mine(k), one.mine(k)) << "run " << k << " has exactly one owner";
  }
  EXPECT_DOUBLE_EQ(zero.my_work(), 10.0);
  EXPECT_DOUBLE_EQ(one.my_work(), 9.0);
}

TEST(RankSweep, MoreRanksThanRunsLeavesSomeRanksIdle) {
  const studies::RankSweep last({3, 3}, on_rank(2, 3));
  EXPECT_FALSE(last.mine(0));
  EXPECT_FALSE(last.mine(1));
  EXPECT_DOUBLE_EQ(last.my_work(), 0.0);
}

TEST(RankSweep, OnOneRankRunsEveryRunInOrderAndLetsAFailureThrough) {
  const studies::RankSweep sweep({1, 5, 2}, on_rank(0, 1));
  std::vector<std::size_t> order;
  const std::vector<nlohmann::json> results = sweep.run([&](std::size_t k) {
    order.push_back(k);
    return nlohmann::json(10 * k);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2}));
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[2].get<int>(), 20);
  EXPECT_THROW(sweep.run([](std::size_t k) -> nlohmann::json {
    if (k == 1) throw sph::InstabilityError("unstable: test");
    return {};
  }),
               sph::InstabilityError);
}

TEST(RankSweep, ARecordSurvivesJsonAndCborToTheBit) {
  studies::RunRecord record;
  record.arrays["u"] = {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23};
  record.numbers["wall_time"] = 1.0 / 7.0;
  const auto bytes = nlohmann::json::to_cbor(studies::to_json(record));
  const studies::RunRecord back = studies::record_from_json(nlohmann::json::from_cbor(bytes));
  EXPECT_EQ(back.array("u"), record.array("u"));
  EXPECT_EQ(back.number("wall_time"), record.number("wall_time"));
}

// summary.json without what depends on the machine and the ranks.
nlohmann::json comparable_summary(const std::string& folder) {
  std::ifstream in(folder + "/summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  // What depends on the run's time or place: its speed, its thread and rank counts, and its
  // provenance (the command names the output folder and the ranks).
  const std::set<std::string> varying = {"wall_time_s", "pair_interactions_per_s", "particle_steps_per_s",
                                         "particle_steps_per_second", "threads", "ranks", "provenance"};
  std::function<void(nlohmann::json&)> strip = [&](nlohmann::json& x) {
    if (x.is_object()) {
      for (auto it = x.begin(); it != x.end();) {
        if (varying.count(it.key())) it = x.erase(it);
        else strip(*it++);
      }
    } else if (x.is_array()) {
      for (auto& y : x) strip(y);
    }
  };
  strip(j);
  return j;
}

std::set<std::string> files_under(const std::string& folder) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), folder).string());
  return files;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_two_ranks_write_what_one_writes(const std::string& study, const std::string& arguments) {
  const std::string one = fresh_folder(study + "_one_rank"), two = fresh_folder(study + "_two_ranks");
  const Outcome a = rbc_study("run " + study + " " + arguments + " --threads 1 --no-plots --output " + one);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Outcome b = rbc_study_on_two_ranks("run " + study + " " + arguments + " --threads 1 --no-plots --output " + two);
  ASSERT_EQ(b.exit_code, 0) << b.output;

  std::ifstream in(two + "/summary.json");
  const nlohmann::json summary_two = nlohmann::json::parse(in);
  EXPECT_EQ(summary_two["ranks"].get<int>(), 2);
  // The command that repeats the run, with its ranks.
  EXPECT_EQ(summary_two["provenance"]["command"].get<std::string>().rfind("mpirun -np 2 rbc-study run " + study, 0), 0u)
      << summary_two["provenance"]["command"];
  EXPECT_EQ(comparable_summary(one), comparable_summary(two));
  const auto h5_one = all_datasets(one + "/results.h5"), h5_two = all_datasets(two + "/results.h5");
  EXPECT_FALSE(h5_one.empty());
  EXPECT_TRUE(h5_one == h5_two) << "results.h5 differs";
  const std::set<std::string> files = files_under(one);
  EXPECT_EQ(files, files_under(two));
  for (const std::string& file : files) {
    const std::string extension = fs::path(file).extension().string();
    if (extension == ".vtp" || extension == ".pvd") {
      EXPECT_EQ(bytes_of(one + "/" + file), bytes_of(two + "/" + file)) << file;
    }
  }
  EXPECT_FALSE(fs::exists(two + "/checkpoints/poiseuille_n010.h5")) << "checkpoints are removed at the end";
}

TEST(RankSweepEndToEnd, PoiseuilleConvergenceOnTwoRanksWritesWhatOneRankWrites) {
  expect_two_ranks_write_what_one_writes("poiseuille-convergence", "--quick --set resolutions=10,20,30");
}

TEST(RankSweepEndToEnd, StabilityMapOnTwoRanksWritesWhatOneRankWrites) {
  expect_two_ranks_write_what_one_writes("stability-map", "--quick --set flows=poiseuille");
}

TEST(RankSweepEndToEnd, CellSweepOnTwoRanksWritesWhatOneRankWrites) {
  // Four cell runs (two moduli, two parameter sets), a tenth of the quick variant's time, with
  // particle and membrane snapshots.
  expect_two_ranks_write_what_one_writes("parachute-stiffness",
                                         "--quick --set end_time=2e-4 --set snapshot_times=1e-4,2e-4 "
                                         "--set diagnostics_interval=1e-4 --set snapshots=true");
}

TEST(RankSweepEndToEnd, ARunGoingUnstableOnOneRankEndsBothWithExitCode3) {
  // At eight times the acoustic bound both runs blow up; the 20-across run (the costlier) is on
  // rank 0, the 10-across one on rank 1; both report the failure of the first run, and the other's
  // after it.
  const std::string folder = fresh_folder("rank_sweep_unstable");
  const Outcome o = rbc_study_on_two_ranks("run poiseuille-convergence --quick --set resolutions=10,20 "
                                           "--set time_step_factor=8 --threads 1 --no-plots --output " + folder);
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_NE(o.output.find("unstable: "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("another run of the sweep stopped too (run 2 of 2): unstable: "), std::string::npos)
      << o.output;
  EXPECT_TRUE(fs::exists(folder + "/vtk/poiseuille_n010_unstable.vtp"));
  EXPECT_TRUE(fs::exists(folder + "/vtk/poiseuille_n020_unstable.vtp"));
  EXPECT_FALSE(fs::exists(folder + "/summary.json"));
  EXPECT_FALSE(fs::exists(folder + "/results.h5"));
}

TEST(RankSweepEndToEnd, AStudyThatDoesNotSpreadItsRunsRefusesSeveralRanks) {
  // The benchmark measures one process's throughput: never on several ranks.
  const std::string folder = fresh_folder("rank_sweep_bench");
  const Outcome o = rbc_study_on_two_ranks("run bench --quick --output " + folder);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("runs on one MPI rank"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(folder));
}

}  // namespace
