// Reading a dataset of a study's results.h5 back with the HDF5 library in the end-to-end tests.
#pragma once

#include <hdf5.h>

#include <map>
#include <stdexcept>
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

// Every dataset of an HDF5 file by path, read as doubles (integers converted).
inline void collect_datasets(hid_t group, const std::string& prefix, std::map<std::string, std::vector<double>>& out) {
  std::vector<std::string> names;
  H5Literate(
      group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  for (const std::string& name : names) {
    const hid_t object = H5Oopen(group, name.c_str(), H5P_DEFAULT);
    if (object < 0) throw std::runtime_error("cannot open " + prefix + name);
    if (H5Iget_type(object) == H5I_GROUP) {
      collect_datasets(object, prefix + name + "/", out);
    } else if (H5Iget_type(object) == H5I_DATASET) {
      const hid_t space = H5Dget_space(object);
      std::vector<double> values(H5Sget_simple_extent_npoints(space));
      const herr_t status = H5Dread(object, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
      H5Sclose(space);
      if (status < 0) throw std::runtime_error("cannot read " + prefix + name);
      out[prefix + name] = std::move(values);
    }
    H5Oclose(object);
  }
}

inline std::map<std::string, std::vector<double>> all_datasets(const std::string& file_name) {
  std::map<std::string, std::vector<double>> out;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot open " + file_name);
  try {
    collect_datasets(file, "", out);
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  return out;
}

}  // namespace rbc_study_test
