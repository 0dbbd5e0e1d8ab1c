// Checkpoint and restart end to end: a checkpoint file reads back to the bit;
// a run stopped by SIGTERM writes its checkpoint and exits with 143, and `--restart` ends it with
// results bitwise equal to an uninterrupted run's; a run killed with SIGKILL twenty times at random
// moments never leaves a half-written file behind, and restarted after each kill still ends
// bitwise equal; a cell run and a suspension stopped and restarted end bitwise too; a restarted
// study's wall time is that of every invocation; the bad uses of --restart are refused.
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
#include "tests/studies/harness/same_results.h"
#include "tests/studies/harness/rbc_study_command.h"
#include "studies/harness/checkpoint.h"
#include "studies/harness/parameters.h"
#include "studies/harness/provenance.h"
#include "studies/scenes/startup_scene.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace rbc_study_test;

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

std::string uninterrupted_run() {
  static const std::string folder = [] {
    // One per process: ctest runs each test in its own process, two at once.
    const std::string f = fresh_process_folder("checkpoint_reference");
    const Outcome o = rbc_study(joined(study_arguments) + " --output " + f);
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return f;
  }();
  return folder;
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
  studies::Checkpoint written{simulation.state(), {}, true, "poiseuille-convergence", "poiseuille_n010", ""};
  written.record.arrays["u"] = {1.0, -2.5, 1e-300};
  written.record.numbers["wall_time"] = 0.1;
  const std::string path = fresh_folder("checkpoint_file") + ".h5";
  studies::write_checkpoint(path, written);
  ASSERT_FALSE(fs::exists(path + ".part"));
  const studies::Checkpoint read = studies::read_checkpoint(path, "poiseuille-convergence");
  EXPECT_TRUE(read.finished);
  EXPECT_EQ(read.study, "poiseuille-convergence");
  EXPECT_EQ(read.run, "poiseuille_n010");
  EXPECT_EQ(read.code_version, studies::code_version());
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
  EXPECT_EQ(a.particles.cell, b.particles.cell);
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

// A checkpoint of a few steps of the Poiseuille start-up at 10 across, at `steps` steps.
studies::Checkpoint small_checkpoint(int steps) {
  studies::ParameterSet p;
  studies::declare_startup_scene_parameters(p, studies::StartupFlowKind::poiseuille);
  studies::StartupScene scene = studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 10, p);
  sph::Simulation simulation(scene.fill.particles, scene.physics, scene.fill.domain);
  simulation.advance_to(steps * simulation.next_time_step());
  return {simulation.state(), {}, false, "poiseuille-convergence", "poiseuille_n010", ""};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// The message a refused file gives, or "" if it is read.
std::string refusal(const std::string& path, const std::string& study = "poiseuille-convergence") {
  try {
    (void)studies::read_checkpoint(path, study);
  } catch (const studies::CheckpointRefused& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, KeepsTwoGenerationsAndRefusesEveryDamagedOrForeignFileByName) {
  const std::string folder = fresh_folder("checkpoint_generations");
  fs::create_directories(folder);
  const std::string path = folder + "/poiseuille_n010.h5";
  const studies::Checkpoint first = small_checkpoint(3), second = small_checkpoint(6);
  studies::write_checkpoint(path, first);
  EXPECT_FALSE(fs::exists(studies::previous_checkpoint(path)));
  studies::write_checkpoint(path, second);
  EXPECT_EQ(studies::previous_checkpoint(path), folder + "/poiseuille_n010.previous.h5");
  EXPECT_EQ(studies::read_checkpoint(path).state.time, second.state.time);
  EXPECT_EQ(studies::read_checkpoint(studies::previous_checkpoint(path)).state.time, first.state.time);
  EXPECT_NE(first.state.time, second.state.time);

  const std::string good = read_text(path);
  ASSERT_GT(good.size(), 4096u);
  const std::string copy = folder + "/copy.h5";
  struct Case {
    std::string what, bytes, study, expected;
  };
  std::string flipped = good;
  flipped[2 * good.size() / 3] ^= 0x10;  // one bit in the particle arrays
  std::string other_format = good;
  other_format.replace(0, 22, "rbc-study checkpoint 9");
  const std::vector<Case> cases = {
      {"cut short", good.substr(0, good.size() / 2), "poiseuille-convergence", "is cut short"},
      {"cut short in its header", good.substr(0, 100), "poiseuille-convergence", "less than its header"},
      {"one bit flipped", flipped, "poiseuille-convergence", "is damaged: the CRC-64"},
      {"of another study", good, "couette-convergence", "is of study 'poiseuille-convergence', not 'couette-convergence'"},
      {"of another format", other_format, "poiseuille-convergence", "is of the format 'rbc-study checkpoint 9'"},
      {"an HDF5 file without the header", good.substr(512), "poiseuille-convergence", "has no checkpoint header"},
      {"not a checkpoint", "set resolutions = 10\n", "poiseuille-convergence", "is not an rbc-study checkpoint"},
  };
  for (const Case& c : cases) {
    write_bytes(copy, c.bytes);
    const std::string message = refusal(copy, c.study);
    EXPECT_NE(message.find("'" + copy + "'"), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.what << ": " << message;
  }
  // The good file is read, the same bytes under another name too.
  write_bytes(copy, good);
  EXPECT_EQ(refusal(copy), "");
}

// The checkpoints of a run stopped part-way with SIGTERM: the folder, with both generations of
// every run that wrote two.
std::string stopped_run(const std::string& name) {
  const std::string folder = fresh_folder(name);
  std::vector<std::string> arguments = study_arguments;
  arguments.insert(arguments.end(), {"--output", folder});
  const pid_t pid = spawn_rbc_study(arguments, folder + ".log");
  wait_until_stepping(folder, 700);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) << read_text(folder + ".log");
  return folder;
}

// The runs' newest checkpoints that have a previous generation beside them.
std::vector<std::string> newest_with_previous(const std::string& folder) {
  std::vector<std::string> newest;
  for (const auto& entry : fs::directory_iterator(folder + "/checkpoints")) {
    const std::string path = entry.path().string();
    if (entry.path().extension() == ".h5" && path.find(".previous.") == std::string::npos &&
        fs::exists(studies::previous_checkpoint(path)))
      newest.push_back(path);
  }
  return newest;
}

TEST(Checkpoint, RestartPassesOverADamagedNewestCheckpointToThePreviousAndEndsBitwise) {
  const std::string reference = uninterrupted_run();
  const std::string folder = stopped_run("checkpoint_damaged_newest");
  const std::vector<std::string> newest = newest_with_previous(folder);
  ASSERT_FALSE(newest.empty()) << "the stopped run kept no second generation";
  for (const std::string& path : newest) {  // cut short, as a crash of the machine leaves a file
    const std::string bytes = read_text(path);
    write_bytes(path, bytes.substr(0, bytes.size() / 3));
  }
  const Outcome o = rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1 --no-plots");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("'" + newest.front() + "' is cut short"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("continues from its previous checkpoint '" + studies::previous_checkpoint(newest.front())),
            std::string::npos)
      << o.output;
  expect_same_results(reference, folder);
}

TEST(Checkpoint, BothGenerationsDamagedAreRefusedWithWhatToDoAndDoingItEndsBitwise) {
  const std::string reference = uninterrupted_run();
  const std::string folder = stopped_run("checkpoint_damaged_both");
  const std::vector<std::string> newest = newest_with_previous(folder);
  ASSERT_FALSE(newest.empty());
  const std::string path = newest.front(), previous = studies::previous_checkpoint(path);
  for (const std::string& file : {path, previous}) {
    std::string bytes = read_text(file);
    bytes[bytes.size() / 2] ^= 0x01;
    write_bytes(file, bytes);
  }
  const Outcome refused = rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1 --no-plots");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  for (const std::string& file : {path, previous})
    EXPECT_NE(refused.output.find("'" + file + "' is damaged"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("remove " + path + " and " + previous), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(folder + "/results.h5"));
  // As it says: that run's checkpoints removed, the restart runs it afresh, the others continue.
  fs::remove(path);
  fs::remove(previous);
  const Outcome o = rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1 --no-plots");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  expect_same_results(reference, folder);
}

TEST(Checkpoint, SigtermStopsWithACheckpointAndRestartEndsBitwiseAsTheUninterruptedRun) {
  const std::string reference = uninterrupted_run();
  const std::string folder = fresh_folder("checkpoint_sigterm");
  const Outcome restarted = stop_and_restart(study_arguments, folder, SIGTERM, 500, "poiseuille-convergence");
  EXPECT_NE(read_text(folder + ".log").find("stopped by SIGTERM"), std::string::npos);
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  expect_same_results(reference, folder);
}

TEST(Checkpoint, ARestartedStudysWallTimeIsThatOfEveryInvocation) {
  using clock = std::chrono::steady_clock;
  const auto seconds_since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  const clock::time_point before_stop = clock::now();
  const std::string folder = stopped_run("checkpoint_wall_time");
  const double stopped_lifetime = seconds_since(before_stop);
  const std::vector<double> stopped =
      nlohmann::json::parse(read_text(folder + "/checkpoints/command.json")).at("stopped_wall_times_s");
  ASSERT_EQ(stopped.size(), 1u) << "the stopped invocation's wall time is kept with its command";
  EXPECT_GT(stopped[0], 0.0);
  EXPECT_LT(stopped[0], stopped_lifetime) << "within the process's lifetime";

  const clock::time_point before_restart = clock::now();
  const Outcome o = rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1 --no-plots");
  const double restart_lifetime = seconds_since(before_restart);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json provenance = nlohmann::json::parse(read_text(folder + "/summary.json")).at("provenance");
  const std::vector<double> invocations = provenance.at("invocation_wall_times_s");
  ASSERT_EQ(invocations.size(), 2u);
  EXPECT_EQ(invocations[0], stopped[0]);
  EXPECT_GT(invocations[1], 0.0);
  EXPECT_LT(invocations[1], restart_lifetime);
  EXPECT_DOUBLE_EQ(provenance.at("wall_time_s").get<double>(), invocations[0] + invocations[1]);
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

TEST(Checkpoint, SuspensionStoppedByInterruptAndRestartedEndsBitwiseAsTheUninterruptedRun) {
  // Every cell's membrane and the suspension's time series in the record.
  const std::vector<std::string> arguments = {"run", "suspension", "--quick", "--threads", "1", "--no-plots",
                                              "--checkpoint-interval", "0.05"};
  const std::string reference = fresh_folder("checkpoint_suspension_reference");
  const Outcome uninterrupted = rbc_study(joined(arguments) + " --output " + reference);
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.output;
  const std::string folder = fresh_folder("checkpoint_suspension");
  const Outcome restarted = stop_and_restart(arguments, folder, SIGINT, 1500, "suspension");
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
