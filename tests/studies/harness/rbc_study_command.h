// Running the rbc-study binary from a test (on one or two MPI ranks), waiting for a run to be
// stepping, and the parameterised check that a bad input exits with code 2, says why and writes
// nothing; shared by the end-to-end suites (test_rbc_study.cc defines the check).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

namespace rbc_study_test {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline Outcome run_command(const std::string& line) {
  Outcome outcome;
  FILE* pipe = popen((line + " 2>&1").c_str(), "r");
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) outcome.output += buffer.data();
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

inline Outcome rbc_study(const std::string& arguments) {
  return run_command(std::string(RBC_STUDY_EXECUTABLE) + " " + arguments);
}

inline Outcome rbc_study_on_two_ranks(const std::string& arguments) {
  return run_command(std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + MPIEXEC_EXECUTABLE +
                     " -np 2 --oversubscribe " + RBC_STUDY_EXECUTABLE + " " + arguments);
}

// The folders the tests write, removed once their test (or, for those a whole test program
// shares, the program) has passed; a failing test leaves its folder to be looked at.
class FolderCleaner : public ::testing::EmptyTestEventListener {
 public:
  static FolderCleaner& instance() {
    static FolderCleaner* cleaner = [] {
      auto* c = new FolderCleaner;  // owned by the listener list
      ::testing::UnitTest::GetInstance()->listeners().Append(c);
      return c;
    }();
    return *cleaner;
  }
  void after_test(const std::filesystem::path& path) { of_test_.push_back(path); }
  void after_program(const std::filesystem::path& path) { of_program_.push_back(path); }
  void OnTestEnd(const ::testing::TestInfo& test) override {
    if (test.result()->Passed()) remove(of_test_);
    of_test_.clear();
  }
  void OnTestProgramEnd(const ::testing::UnitTest& unit) override {
    if (unit.Passed()) remove(of_program_);
    of_program_.clear();
  }

 private:
  static void remove(const std::vector<std::filesystem::path>& paths) {
    std::error_code ignored;
    for (const std::filesystem::path& path : paths) {
      std::filesystem::remove_all(path, ignored);
      std::filesystem::remove(path.string() + ".log", ignored);
    }
  }
  std::vector<std::filesystem::path> of_test_, of_program_;
};

inline std::filesystem::path test_folder_path(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("rbc_study_" + name);
}

// A folder under the test temporary directory that does not exist (yet), removed (with its
// `.log` beside it) when the test that asked for it has passed.
inline std::string fresh_folder(const std::string& name) {
  const std::filesystem::path path = test_folder_path(name);
  std::filesystem::remove_all(path);
  FolderCleaner::instance().after_test(path);
  return path.string();
}

// The same for a folder that the tests of one process share (a reference run made once): its
// name carries the process id, since ctest runs two test processes at once, and it is removed
// when the whole test program has passed.
inline std::string fresh_process_folder(const std::string& name) {
  const std::filesystem::path path = test_folder_path(name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  FolderCleaner::instance().after_program(path);
  return path.string();
}

// Waits until the run writing into `folder` has written its first checkpoint (it is then past its
// start-up and stepping, its stop handlers installed), and `delay_ms` more.
inline void wait_until_stepping(const std::string& folder, int delay_ms) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto has_checkpoint = [&] {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder + "/checkpoints", error))
      if (entry.path().extension() == ".h5") return true;
    return false;
  };
  while (!has_checkpoint() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
}

// What a bad input is, the arguments that give it, and what the message must contain.
struct BadInput {
  std::string what, arguments;
  std::vector<std::string> message_parts;
};

inline void PrintTo(const BadInput& bad, std::ostream* out) { *out << bad.what; }

inline std::string identifier(const std::string& text) {
  std::string name = text;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// Test names from the inputs' descriptions.
inline std::string bad_input_name(const ::testing::TestParamInfo<BadInput>& info) {
  return identifier(info.param.what);
}

class RefusedInput : public ::testing::TestWithParam<BadInput> {};

}  // namespace rbc_study_test
