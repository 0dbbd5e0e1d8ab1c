// What the end-to-end tests of restarts compare: a run's results against an uninterrupted run's,
// to the bit (every dataset of results.h5, every VTK file).
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/studies/harness/hdf5_read.h"

namespace rbc_study_test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void expect_same_results(const std::string& reference, const std::string& folder) {
  const auto a = all_datasets(reference + "/results.h5"), b = all_datasets(folder + "/results.h5");
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, values] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    // To the bit: a NaN (a hematocrit of no flow at rest) equals the same NaN.
    const std::vector<double>& other = b.at(name);
    EXPECT_TRUE(values.size() == other.size() &&
                std::memcmp(values.data(), other.data(), values.size() * sizeof(double)) == 0)
        << name << " differs from the uninterrupted run's";
  }
  std::size_t snapshots = 0;
  for (const auto& entry : std::filesystem::directory_iterator(reference + "/vtk")) {
    const std::filesystem::path other = std::filesystem::path(folder) / "vtk" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(other)) << other;
    EXPECT_EQ(read_text(entry.path()), read_text(other)) << other << " differs from the uninterrupted run's";
    ++snapshots;
  }
  EXPECT_GT(snapshots, 4u);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(folder) / "checkpoints")) << "the checkpoints stay after the study ended";
}


}  // namespace rbc_study_test
