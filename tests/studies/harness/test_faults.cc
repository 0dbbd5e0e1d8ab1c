// Faults of the file system a run stands on, injected: a disk that fills up at any point of a
// study (a small tmpfs where the test may mount one; everywhere, a full disk injected by a
// preloaded library, tests/studies/harness/full_disk.c, which also gives a quota exceeded, an I/O
// error and a permission withdrawn) ends the run with exit code 5, a message
// naming the file and the system's reason and the command that continues, and no half-written
// file; once the fault is removed, --restart ends with results bitwise equal to an uninterrupted
// run's. A plot script that cannot write its figure ends the study with exit code 6, its results
// whole. A rank killed outright in a two-rank sweep leaves runs that a restart on one rank or on
// two finishes to the bit. (The damaged checkpoints are in test_checkpoint.cc.)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <ostream>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "studies/harness/checkpoint.h"
#include "tests/studies/harness/rbc_study_command.h"
#include "tests/studies/harness/same_results.h"

namespace {

namespace fs = std::filesystem;
using namespace rbc_study_test;

// Two resolutions, five snapshots each, a checkpoint at the end of each, and the plots. (With
// checkpoints by the wall clock, how many a run writes, and so how full a disk it leaves, would
// depend on how fast the machine runs it.)
const std::string study_arguments =
    "run poiseuille-convergence --quick --set resolutions=10,20 --threads 1 --checkpoint-interval 0";

std::string uninterrupted_run() {
  static const std::string folder = [] {
    // One per process: ctest runs each test in its own process, two at once.
    const std::string f = fresh_process_folder("faults_reference");
    const Outcome o = rbc_study(study_arguments + " --output " + f);
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return f;
  }();
  return folder;
}

// The bytes of a results folder's files but the plots (whose size depends on the machine's fonts
// and image libraries), and what a tmpfs charges for them (whole 4 kB pages).
std::uintmax_t bytes_in(const std::string& folder, bool in_pages) {
  std::uintmax_t total = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().parent_path().filename() != "plots") {
      const std::uintmax_t size = entry.file_size();
      total += in_pages ? (size + 4095) / 4096 * 4096 : size;
    }
  return total;
}

std::vector<std::string> partial_files(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(folder, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error))
    if (it->path().extension() == ".part") found.push_back(it->path().string());
  return found;
}

// A disk of `bytes` for the folder: a tmpfs mounted there, or (when `injected`, or when mounting
// is not allowed) the preloaded library that fails the writes under it past that many bytes.
class SmallDisk {
 public:
  SmallDisk(const std::string& folder, std::uintmax_t bytes, bool injected, const std::string& error = "ENOSPC")
      : folder_(folder) {
    fs::create_directories(folder);
    folder_ = fs::canonical(folder).string();
    if (!injected) {
      const std::string options = "size=" + std::to_string(bytes);
      mounted_ = ::mount("tmpfs", folder_.c_str(), "tmpfs", 0, options.c_str()) == 0;
    }
    if (!mounted_)
      environment_ = std::string("LD_PRELOAD=") + RBC_FULL_DISK_LIBRARY + " RBC_FULL_DISK_FOLDER=" + folder_ +
                     " RBC_FULL_DISK_BYTES=" + std::to_string(bytes) + " RBC_FULL_DISK_ERROR=" + error + " ";
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(folder_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  const std::string& folder() const { return folder_; }
  bool mounted() const { return mounted_; }
  // The command line prefix that runs a program on this disk.
  const std::string& environment() const { return environment_; }
  // The fault removed: room enough.
  void free_space() {
    if (mounted_) ::mount("tmpfs", folder_.c_str(), "tmpfs", MS_REMOUNT, "size=256m");
    environment_.clear();
  }

 private:
  std::string folder_, environment_;
  bool mounted_ = false;
};

struct DiskCase {
  bool injected;
  double fraction;  // of the uninterrupted run's files
  std::string error = "ENOSPC";  // injected: ENOSPC, EDQUOT, EIO or EACCES (tests/studies/harness/full_disk.c)
  std::string reason = "No space left on device";  // as the message must give it
};

void PrintTo(const DiskCase& c, std::ostream* out) {
  *out << (c.injected ? "an injected " + c.error : std::string("a tmpfs")) << " at " << c.fraction << " of the run's files";
}

std::string case_name(const ::testing::TestParamInfo<DiskCase>& info) {
  return (info.param.injected ? "injected_" + info.param.error : std::string("tmpfs")) + "_" +
         std::to_string(static_cast<int>(std::lround(100 * info.param.fraction))) + "_percent";
}

class FullDisk : public ::testing::TestWithParam<DiskCase> {};

TEST_P(FullDisk, EndsWithItsExitCodeNamingTheFileAndRestartEndsBitwise) {
  const std::string reference = uninterrupted_run();
  const DiskCase c = GetParam();
  const std::string name = case_name(::testing::TestParamInfo<DiskCase>(c, 0));
  const std::uintmax_t size = static_cast<std::uintmax_t>(c.fraction * bytes_in(reference, !c.injected));
  SmallDisk small(fresh_folder("faults_" + name), size, c.injected, c.error);
  if (!c.injected && !small.mounted()) GTEST_SKIP() << "a tmpfs cannot be mounted here; the injected cases stand in";
  const std::string folder = small.folder() + "/results";
  const Outcome full = run_command(small.environment() + RBC_STUDY_EXECUTABLE + " " + study_arguments +
                                   " --output " + folder);
  EXPECT_TRUE(partial_files(small.folder()).empty()) << partial_files(small.folder()).front();
  ASSERT_TRUE(full.exit_code == 5 || full.exit_code == 6) << full.output;
  const std::size_t said = full.output.find("cannot write '");
  std::cout << name << ": exit code " << full.exit_code << ", "
            << (said == std::string::npos ? std::string("?") : full.output.substr(said, full.output.find('\n', said) - said))
            << "\n";
  if (full.exit_code == 5) {
    EXPECT_NE(full.output.find("cannot write '" + folder + "/"), std::string::npos) << full.output;
    EXPECT_NE(full.output.find("': " + c.reason), std::string::npos) << full.output;
    EXPECT_NE(full.output.find("--restart " + folder), std::string::npos) << full.output;
    small.free_space();
    const Outcome restarted = rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1");
    ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  } else {  // the results written, the plots not
    EXPECT_NE(full.output.find("plot: cannot write '" + folder + "/plots/"), std::string::npos) << full.output;
    EXPECT_NE(full.output.find(c.reason), std::string::npos) << full.output;
    EXPECT_NE(full.output.find("the results and the verdict are complete"), std::string::npos) << full.output;
  }
  EXPECT_TRUE(partial_files(small.folder()).empty()) << partial_files(small.folder()).front();
  expect_same_results(reference, folder);
}

// Points of the run the disk fills at, as fractions of the finished run's files without its
// plots (the checkpoints, removed at the end, are more than half of what the run holds at once):
// the first resolution's checkpoint, the second's snapshots, its checkpoint, results.h5 and the
// tables; each fraction the middle of the range of disk sizes that fills there. The injected disk
// counts every byte written, the files rewritten too, and so fills earlier; with it, a quota
// exceeded, an I/O error and a permission withdrawn part-way (which root cannot be refused
// otherwise).
INSTANTIATE_TEST_SUITE_P(Faults, FullDisk,
                         ::testing::Values(DiskCase{false, 0.39}, DiskCase{false, 0.68}, DiskCase{false, 1.17},
                                           DiskCase{false, 1.71}, DiskCase{false, 1.98}, DiskCase{true, 0.12},
                                           DiskCase{true, 0.82}, DiskCase{true, 1.5},
                                           DiskCase{true, 0.82, "EDQUOT", "Disk quota exceeded"},
                                           DiskCase{true, 0.82, "EIO", "Input/output error"},
                                           DiskCase{true, 0.82, "EACCES", "Permission denied"}),
                         case_name);

TEST(Faults, AFullDiskUnderATwoRankSweepEndsEveryRankWithExitCode5AndOneRankFinishesItBitwise) {
  const std::string reference = uninterrupted_run();
  const std::uintmax_t size = static_cast<std::uintmax_t>(0.88 * bytes_in(reference, true));
  SmallDisk small(fresh_folder("faults_two_ranks"), size, false);
  const std::string folder = small.folder() + "/results";
  const Outcome full = run_command(small.environment() + "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                                   MPIEXEC_EXECUTABLE + " -np 2 --oversubscribe " + RBC_STUDY_EXECUTABLE + " " +
                                   study_arguments + " --no-plots --output " + folder);
  EXPECT_EQ(full.exit_code, 5) << full.output;
  for (const std::string rank : {"0", "1"})
    EXPECT_NE(full.output.find("rbc-study (rank " + rank + "): cannot write '" + folder + "/"), std::string::npos)
        << full.output;
  EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
  EXPECT_NE(full.output.find("continue with: mpirun -np 2 rbc-study run poiseuille-convergence --restart " + folder),
            std::string::npos)
      << full.output;
  EXPECT_TRUE(partial_files(small.folder()).empty()) << partial_files(small.folder()).front();
  small.free_space();
  const Outcome restarted = rbc_study("run poiseuille-convergence --restart " + folder + " --threads 1");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  expect_same_results(reference, folder);
}

// Starts a shell command line in the background; returns its process id (the command's own, by
// exec).
pid_t in_background(const std::string& line) {
  const pid_t pid = fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

TEST(Faults, AnOutputFolderRemovedWhileTheStudyRunsEndsItWithExitCode5) {
  const std::string folder = fresh_folder("faults_folder_removed");
  const pid_t pid = in_background(std::string("exec ") + RBC_STUDY_EXECUTABLE +
                                  " run poiseuille-convergence --quick --set resolutions=20,40 --set times=0.0225,1.5 "
                                  "--threads 1 --no-plots --checkpoint-interval 0.05 --output " + folder + " > " +
                                  folder + ".log 2>&1");
  ASSERT_GT(pid, 0);
  wait_until_stepping(folder, 0);
  fs::remove_all(folder);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string log = read_text(folder + ".log");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 5) << log;
  EXPECT_NE(log.find("cannot write '" + folder + "/"), std::string::npos) << log;
  EXPECT_NE(log.find("No such file or directory"), std::string::npos) << log;
  EXPECT_NE(log.find("run the study again"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(folder + "/results.h5")) << "the study went on in a folder made anew";
}

// The ranks (children) of the mpirun with process id `mpirun`.
std::vector<pid_t> ranks_of(pid_t mpirun) {
  std::vector<pid_t> ranks;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = read_text(entry.path() / "stat");
    const std::size_t end = stat.rfind(')');
    if (end == std::string::npos) continue;
    std::istringstream fields(stat.substr(end + 2));
    char state = 0;
    pid_t parent = 0;
    fields >> state >> parent;
    if (parent == mpirun && stat.find("(rbc-study)") != std::string::npos) ranks.push_back(std::stoi(name));
  }
  return ranks;
}

TEST(Faults, ARankKilledInATwoRankSweepLeavesRunsThatAnyRankCountFinishesBitwise) {
  // Long enough (about 9 s on one thread) to be killed part-way.
  const std::string arguments = "run poiseuille-convergence --quick --set resolutions=20,40 --set times=0.0225,1.5 "
                                "--threads 1 --no-plots --checkpoint-interval 0.05";
  const std::string reference = fresh_folder("faults_killed_rank_reference");
  const Outcome uninterrupted = rbc_study(arguments + " --output " + reference);
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.output;

  const std::string folder = fresh_folder("faults_killed_rank");
  const std::string line = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 exec ") +
                           MPIEXEC_EXECUTABLE + " -np 2 --oversubscribe " + RBC_STUDY_EXECUTABLE + " " + arguments +
                           " --output " + folder + " > " + folder + ".log 2>&1";
  const pid_t mpirun = in_background(line);
  ASSERT_GT(mpirun, 0);
  // Rank 1's run (20 across, the cheaper) finished, rank 0's (40 across) part-way: rank 0 killed
  // outright.
  const std::string finished = folder + "/checkpoints/poiseuille_n020.h5",
                    unfinished = folder + "/checkpoints/poiseuille_n040.h5";
  auto has_finished = [&] {
    try {
      return fs::exists(finished) && studies::read_checkpoint(finished).finished;
    } catch (const studies::CheckpointRefused&) {
      return false;
    }
  };
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!has_finished() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::vector<pid_t> ranks = ranks_of(mpirun);
  ASSERT_EQ(ranks.size(), 2u) << read_text(folder + ".log");
  for (const pid_t rank : ranks)
    if (read_text("/proc/" + std::to_string(rank) + "/environ").find(std::string("OMPI_COMM_WORLD_RANK=0") + '\0') !=
        std::string::npos)
      ::kill(rank, SIGKILL);
  int status = 0;
  ::waitpid(mpirun, &status, 0);
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the sweep ended before the kill? "
                                                              << read_text(folder + ".log");
  EXPECT_FALSE(fs::exists(folder + "/results.h5"));
  ASSERT_TRUE(fs::exists(folder + "/checkpoints/command.json"));
  EXPECT_TRUE(studies::read_checkpoint(finished).finished) << "the other rank's finished run is kept";
  // Killed between a checkpoint's two renames (the newest to the previous, the new file to the
  // newest), the run's last checkpoint is its previous generation, which a restart reads.
  const std::string last = fs::exists(unfinished) ? unfinished : studies::previous_checkpoint(unfinished);
  ASSERT_TRUE(fs::exists(last)) << "the killed rank's run has its last checkpoint";
  EXPECT_FALSE(studies::read_checkpoint(last).finished) << "the killed rank's run was part-way";

  // Finished on one rank, and on two, from copies of what the killed sweep left.
  for (const int count : {1, 2}) {
    const std::string copy = fresh_folder("faults_killed_rank_restart_on_" + std::to_string(count));
    fs::copy(folder, copy, fs::copy_options::recursive);
    const std::string restart = "run poiseuille-convergence --restart " + copy + " --threads 1 --no-plots";
    const Outcome o = count == 1 ? rbc_study(restart) : rbc_study_on_two_ranks(restart);
    ASSERT_EQ(o.exit_code, 0) << o.output;
    expect_same_results(reference, copy);
  }
}

TEST(Faults, APlotThatCannotBeWrittenEndsWithExitCode6AndLeavesNoPartFile) {
  const std::string reference = uninterrupted_run();
  const std::string folder = fresh_folder("faults_plots");
  fs::create_directories(folder + "/plots");
  // The full disk under plots/ only: the study writes its results, the plot script cannot.
  SmallDisk plots(folder + "/plots", 20000, true);
  const Outcome o = run_command(plots.environment() + RBC_STUDY_EXECUTABLE + " " + study_arguments + " --output " +
                                folder);
  EXPECT_EQ(o.exit_code, 6) << o.output;
  EXPECT_NE(o.output.find("plot: cannot write '" + folder + "/plots/"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("No space left on device"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("verdict: PASS"), std::string::npos) << o.output;
  EXPECT_TRUE(partial_files(folder).empty()) << partial_files(folder).front();
  expect_same_results(reference, folder);
}

}  // namespace
