// Checkpoint and restart end to end: a checkpoint file reads back to the bit;
// a run stopped by SIGTERM writes its checkpoint and exits with 143, and `--restart` ends it with
// results bitwise equal to an uninterrupted run's; a run killed with SIGKILL twenty times at random
// moments never leaves a half-written file behind, and restarted after each kill still ends
// bitwise equal; the bad uses of --restart are refused.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"
#include "studies/harness/checkpoint.h"
#include "studies/harness/parameters.h"
#include "studies/scenes/startup_scene.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace rbc_study_test;

// Long enough (about 2 s on one thread after the 1 s start-up) to be stopped part-way.
// Long enough (about 9 s on one thread) that the random kills below, 0.3-3 s after a start, land
// mostly while it runs, on the machine's faster days too.
const std::vector<std::string> study_arguments = {"run", "poiseuille-convergence", "--quick", "--set",
                                                  "resolutions=20,40", "--set", "times=0.0225,1.5",
                                                  "--threads", "1", "--no-plots", "--checkpoint-interval", "0.05"};

std::string joined(const std::vector<std::string>& arguments) {
  std::string line;
  for (const auto& a : arguments) line += " " + a;
  return line;
}

// Starts rbc-study with `arguments`, its output to `log`; returns the process id.
pid_t spawn_rbc_study(const std::vector<std::string>& arguments, const std::string& log) {
  std::vector<std::string> words = {RBC_STUDY_EXECUTABLE};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int status = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(status, 0) << "cannot start " << argv[0];
  return pid;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What is wrong with a file a reader may open (empty if nothing): every .h5 opens and every
// dataset reads (a checkpoint reads back whole), every VTK file is whole XML and a .vtp has
// points, every .json parses, every table ends with its newline.
std::string defect(const fs::path& file) {
  const std::string name = file.string(), extension = file.extension().string();
  try {
    if (extension == ".h5") {
      if (file.parent_path().filename() == "checkpoints") (void)studies::read_checkpoint(name);
      if (all_datasets(name).empty()) return "no datasets";
    } else if (extension == ".vtp" || extension == ".vtu" || extension == ".pvd") {
      std::string text = read_text(file);
      while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
      if (text.size() < 10 || text.compare(text.size() - 10, 10, "</VTKFile>") != 0) return "not closed";
      if (extension == ".vtp") {
        vtkNew<vtkXMLPolyDataReader> reader;
        reader->SetFileName(name.c_str());
        reader->Update();
        if (reader->GetOutput()->GetNumberOfPoints() == 0) return "no points";
      }
    } else if (extension == ".json") {
      if (nlohmann::json::parse(read_text(file)).is_null()) return "empty";
    } else if (extension == ".txt" || extension == ".md" || extension == ".tex" || extension == ".csv") {
      const std::string text = read_text(file);
      if (text.empty() || text.back() != '\n') return "does not end with its newline";
    } else {
      return "a file no study writes";
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> defects_in(const std::string& folder) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file() || entry.path().extension() == ".part") continue;  // no reader opens those
    const std::string d = defect(entry.path());
    if (!d.empty()) found.push_back(entry.path().string() + ": " + d);
  }
  return found;
}

void expect_same_results(const std::string& reference, const std::string& folder) {
  const auto a = all_datasets(reference + "/results.h5"), b = all_datasets(folder + "/results.h5");
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, values] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(values == b.at(name)) << name << " differs from the uninterrupted run's";
  }
  std::size_t snapshots = 0;
  for (const auto& entry : fs::directory_iterator(reference + "/vtk")) {
    const fs::path other = fs::path(folder) / "vtk" / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(read_text(entry.path()), read_text(other)) << other << " differs from the uninterrupted run's";
    ++snapshots;
  }
  EXPECT_GT(snapshots, 4u);
  EXPECT_FALSE(fs::exists(fs::path(folder) / "checkpoints")) << "the checkpoints stay after the study ended";
}

std::string uninterrupted_run() {
  static const std::string folder = [] {
    const std::string f = fresh_folder("checkpoint_reference");
    const Outcome o = rbc_study(joined(study_arguments) + " --output " + f);
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return f;
  }();
  return folder;
}

// Waits until the run writing into `folder` has written its first checkpoint (it is then past its
// start-up and stepping, its stop handlers installed), and `delay_ms` more.
void wait_until_stepping(const std::string& folder, int delay_ms) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto has_checkpoint = [&] {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder + "/checkpoints", error))
      if (entry.path().extension() == ".h5") return true;
    return false;
  };
  while (!has_checkpoint() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
}

// Stops a run with `signal` `delay_ms` after its first checkpoint, expects exit code 128 + signal,
// restarts it, and returns the restart's outcome.
Outcome stop_and_restart(const std::vector<std::string>& arguments, const std::string& folder, int signal,
                         int delay_ms, const std::string& study) {
  std::vector<std::string> with_output = arguments;
  with_output.insert(with_output.end(), {"--output", folder});
  const pid_t pid = spawn_rbc_study(with_output, folder + ".log");
  wait_until_stepping(folder, delay_ms);
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string log = read_text(folder + ".log");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + signal) << "the run ended before the signal? " << log;
  EXPECT_NE(log.find("--restart " + folder), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(folder + "/results.h5")) << "a stopped study has no results yet";
  return rbc_study("run " + study + " --restart " + folder + " --threads 1 --no-plots");
}

TEST(Checkpoint, FileReadsBackToTheBit) {
  studies::ParameterSet p;
  studies::declare_startup_scene_parameters(p, studies::StartupFlowKind::poiseuille);
  p.set("viscous_integration", "crank_nicolson");
  studies::StartupScene scene = studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 10, p);
  sph::Simulation simulation(scene.fill.particles, scene.physics, scene.fill.domain);
  simulation.advance_to(20 * simulation.next_time_step());
  studies::Checkpoint written{simulation.state(), {}, true};
  written.record.arrays["u"] = {1.0, -2.5, 1e-300};
  written.record.numbers["wall_time"] = 0.1;
  const std::string path = fresh_folder("checkpoint_file") + ".h5";
  studies::write_checkpoint(path, written);
  ASSERT_FALSE(fs::exists(path + ".part"));
  const studies::Checkpoint read = studies::read_checkpoint(path);
  EXPECT_TRUE(read.finished);
  EXPECT_EQ(read.record.arrays, written.record.arrays);
  EXPECT_EQ(read.record.numbers, written.record.numbers);
  const sph::SimulationState &a = written.state, &b = read.state;
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.vx, b.particles.vx);
  EXPECT_EQ(a.particles.ax, b.particles.ax);
  EXPECT_EQ(a.particles.rho, b.particles.rho);
  EXPECT_EQ(a.particles.wall_depth, b.particles.wall_depth);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.kind, b.particles.kind);
  EXPECT_EQ(a.particles.ring, b.particles.ring);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.built_x, b.built_x);
  EXPECT_EQ(a.neighbour_builds, b.neighbour_builds);
  EXPECT_EQ(a.viscous_operator.weight, b.viscous_operator.weight);
  ASSERT_TRUE(a.implicit_viscosity.warm);
  EXPECT_EQ(a.implicit_viscosity.increment_x, b.implicit_viscosity.increment_x);
  EXPECT_EQ(a.implicit_viscosity.half_steps, b.implicit_viscosity.half_steps);
  // And a simulation restored from it continues as the original.
  sph::Simulation restored(scene.fill.particles, scene.physics, scene.fill.domain);
  restored.restore(b);
  simulation.advance_to(40 * restored.next_time_step());
  restored.advance_to(40 * restored.next_time_step());
  EXPECT_EQ(simulation.particles().vx, restored.particles().vx);
}

TEST(Checkpoint, SigtermStopsWithACheckpointAndRestartEndsBitwiseAsTheUninterruptedRun) {
  const std::string reference = uninterrupted_run();
  const std::string folder = fresh_folder("checkpoint_sigterm");
  const Outcome restarted = stop_and_restart(study_arguments, folder, SIGTERM, 500, "poiseuille-convergence");
  EXPECT_NE(read_text(folder + ".log").find("stopped by SIGTERM"), std::string::npos);
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  expect_same_results(reference, folder);
}

TEST(Checkpoint, CellRunStoppedByInterruptAndRestartedEndsBitwiseAsTheUninterruptedRun) {
  // The membrane, two phases and the cell's diagnostics, snapshots and contours in the record;
  // the implicit viscosity's state (the previous step's wall velocities, the start's half steps).
  const std::vector<std::string> arguments = {
      "run", "parachute", "--quick", "--set", "end_time=0.003", "--set", "snapshot_times=0.0015,0.003",
      "--set", "parameter_sets=physiological", "--threads", "1", "--no-plots", "--checkpoint-interval", "0.05"};
  const std::string reference = fresh_folder("checkpoint_cell_reference");
  const Outcome uninterrupted = rbc_study(joined(arguments) + " --output " + reference);
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.output;
  const std::string folder = fresh_folder("checkpoint_cell");
  const Outcome restarted = stop_and_restart(arguments, folder, SIGINT, 1500, "parachute");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  expect_same_results(reference, folder);
}

TEST(Checkpoint, KilledTwentyTimesLeavesNoHalfWrittenFileAndStillEndsBitwiseEqual) {
  const std::string reference = uninterrupted_run();
  const std::string folder = fresh_folder("checkpoint_sigkill");
  std::mt19937 random(2026);
  std::uniform_int_distribution<int> moment_ms(300, 3000);
  int killed_part_way = 0;
  for (int k = 0; k < 20; ++k) {
    std::vector<std::string> arguments;
    if (fs::exists(folder + "/checkpoints/command.json"))
      arguments = {"run", "poiseuille-convergence", "--restart", folder, "--threads", "1", "--no-plots",
                   "--checkpoint-interval", "0.05"};
    else {
      arguments = study_arguments;
      arguments.insert(arguments.end(), {"--output", folder});
    }
    const pid_t pid = spawn_rbc_study(arguments, folder + ".log");
    std::this_thread::sleep_for(std::chrono::milliseconds(moment_ms(random)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++killed_part_way;
    else ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_text(folder + ".log");
    if (fs::exists(folder)) {
      const std::vector<std::string> found = defects_in(folder);
      EXPECT_TRUE(found.empty()) << "after kill " << k << ": " << found.front();
    }
  }
  EXPECT_GE(killed_part_way, 10) << "most kills must land while the study runs";
  const Outcome last = fs::exists(folder + "/checkpoints/command.json")
                           ? rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1 --no-plots")
                           : rbc_study(joined(study_arguments) + " --output " + folder);
  ASSERT_EQ(last.exit_code, 0) << last.output;
  expect_same_results(reference, folder);
}

TEST(Checkpoint, BadRestartsAreRefused) {
  const std::string empty = fresh_folder("checkpoint_none");
  fs::create_directories(empty);
  Outcome o = rbc_study("run poiseuille-convergence --restart " + empty);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("no checkpointed run there"), std::string::npos) << o.output;

  o = rbc_study("run channel-reference --restart " + empty);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("keeps no checkpoints"), std::string::npos) << o.output;

  o = rbc_study("run poiseuille-convergence --checkpoint-interval -1");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--checkpoint-interval"), std::string::npos) << o.output;

  // A stopped run to restart wrongly.
  const std::string folder = fresh_folder("checkpoint_misuse");
  std::vector<std::string> arguments = study_arguments;
  arguments.insert(arguments.end(), {"--output", folder});
  const pid_t pid = spawn_rbc_study(arguments, folder + ".log");
  wait_until_stepping(folder, 200);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << read_text(folder + ".log");

  o = rbc_study("run couette-convergence --restart " + folder);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("of study 'poiseuille-convergence'"), std::string::npos) << o.output;
  o = rbc_study("run poiseuille-convergence --restart " + folder + " --set body_force=1e-4");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("parameter 'body_force'"), std::string::npos) << o.output;
  o = rbc_study("run poiseuille-convergence --restart " + folder + " --output " + folder + "_elsewhere");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_FALSE(fs::exists(folder + "_elsewhere"));
  // The same parameters given again are fine, and a check's bound may change (it judges the results,
  // it does not change them): it continues, and is judged by the bound given.
  o = rbc_study("run poiseuille-convergence --restart " + folder +
                " --set resolutions=20,40 --set check.L2_order=3 --no-plots");
  EXPECT_EQ(o.exit_code, 4) << o.output;
  EXPECT_NE(o.output.find("L2_order [n = 20 -> 40"), std::string::npos) << o.output;
}

}  // namespace
