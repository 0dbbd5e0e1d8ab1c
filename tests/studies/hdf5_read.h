// Reading a dataset of a study's results.h5 back with the HDF5 library in the end-to-end tests.
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace rbc_study_test {

// The values of the dataset at `path` (empty if the file or the dataset is missing).
inline std::vector<double> read_dataset(const std::string& file_name, const std::string& path) {
  const hid_t file = H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return {};
  std::vector<double> values;
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0) {
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    values.resize(H5Sget_simple_extent_npoints(space));
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Fclose(file);
  return values;
}

}  // namespace rbc_study_test
