// Determinism: the same inputs and thread count give bitwise the same results,
// and one and two threads agree to 1e-12 relative; on the start-up flow, on a cell run (the
// membrane forces, the multiphase momentum equation) and with implicit viscosity. Every sum of
// the step is over one particle's neighbours in the list's order, and the conjugate gradients'
// dot products are summed per block of rows and then over the blocks in order, so no result
// depends on how the particles are shared out between threads (they come out bitwise equal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

// A run's dataset; `exit_code` is what the run must end with (4 where its verdict fails: what is
// tested here is that the results are the same, whatever their accuracy).
std::vector<double> run_and_read(const std::string& name, const std::string& arguments, int threads,
                                 const std::string& dataset, int exit_code) {
  const std::string output = fresh_folder(name + "_" + std::to_string(threads));
  const Outcome o = rbc_study(arguments + " --no-plots --threads " + std::to_string(threads) + " --output " + output);
  EXPECT_EQ(o.exit_code, exit_code) << o.output;
  return read_dataset(output + "/results.h5", dataset);
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0.0, d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    scale = std::max(scale, std::abs(b[k]));
    d = std::max(d, std::abs(a[k] - b[k]));
  }
  return d / scale;
}

void expect_deterministic(const std::string& name, const std::string& arguments, const std::string& dataset,
                          int exit_code = 0) {
  const std::vector<double> first = run_and_read(name + "_a", arguments, 2, dataset, exit_code);
  const std::vector<double> second = run_and_read(name + "_b", arguments, 2, dataset, exit_code);
  const std::vector<double> one_thread = run_and_read(name + "_c", arguments, 1, dataset, exit_code);
  ASSERT_FALSE(first.empty()) << dataset;
  ASSERT_EQ(first.size(), second.size());
  ASSERT_EQ(first.size(), one_thread.size());
  EXPECT_EQ(first, second) << "two runs on 2 threads differ";
  EXPECT_LE(max_relative_difference(one_thread, first), 1e-12);
}

TEST(Determinism, StartupFlowIsBitwiseRepeatableAndAgreesAcrossThreadCounts) {
  expect_deterministic("determinism_poiseuille", "run poiseuille-convergence --quick --set snapshots=false",
                       "poiseuille/n020/t1/u_sph");
}

TEST(Determinism, ImplicitViscosityIsBitwiseRepeatableAndAgreesAcrossThreadCounts) {
  // At the acoustic step Crank-Nicolson's time error dominates the impulsive start (L2 at t =
  // 0.0225 s does not fall from 10 to 20 across): the order check fails, exit code 4.
  expect_deterministic("determinism_crank_nicolson",
                       "run poiseuille-convergence --quick --set snapshots=false --set viscous_integration=crank_nicolson "
                       "--set time_step_factor=4",
                       "poiseuille/n020/t1/u_sph", 4);
}

TEST(Determinism, CellRunIsBitwiseRepeatableAndAgreesAcrossThreadCounts) {
  expect_deterministic("determinism_parachute",
                       "run parachute --quick --set parameter_sets=thesis --set end_time=0.0005 "
                       "--set snapshot_times=0.0005 --set diagnostics_interval=0.0001 --set snapshots=false",
                       "thesis/contours/t0/x");
}

}  // namespace
