#include "hdf5_file.h"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>

#include "output_directory.h"

namespace studies {

namespace {
void require(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}
}  // namespace

Hdf5File::Hdf5File(const std::string& path) : path_(path) {
  file_ = H5Fcreate(OutputDirectory::temporary(path).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("HDF5: cannot create '" + path + "'");
}

Hdf5File::~Hdf5File() {
  // Not closed: the run failed part-way; leave no half-written file behind.
  if (file_ >= 0) {
    H5Fclose(file_);
    std::remove(OutputDirectory::temporary(path_).c_str());
  }
}

// Opens the group at a path like "a/b/c", creating each missing level (H5Lexists needs the
// levels above the one it tests to exist).
long long Hdf5File::open_group(const std::string& group) {
  hid_t current = H5Gopen2(file_, "/", H5P_DEFAULT);
  std::size_t begin = 0;
  while (current >= 0 && begin < group.size()) {
    std::size_t end = group.find('/', begin);
    if (end == std::string::npos) end = group.size();
    const std::string level = group.substr(begin, end - begin);
    begin = end + 1;
    if (level.empty()) continue;
    const hid_t next = H5Lexists(current, level.c_str(), H5P_DEFAULT) > 0
                           ? H5Gopen2(current, level.c_str(), H5P_DEFAULT)
                           : H5Gcreate2(current, level.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(current);
    current = next;
  }
  if (current < 0) throw std::runtime_error("HDF5: cannot open group '" + group + "'");
  return current;
}

void Hdf5File::write_array(const std::string& group, const std::string& name, long long file_type,
                           long long memory_type, const void* data, std::size_t size) {
  const hid_t g = open_group(group);
  const hsize_t extent = size;
  const hid_t space = H5Screate_simple(1, &extent, nullptr);
  const hid_t set = H5Dcreate2(g, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
  H5Gclose(g);
  require(status, "writing " + group + "/" + name);
}

void Hdf5File::write(const std::string& group, const std::string& name, const std::vector<double>& values) {
  write_array(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size());
}

void Hdf5File::write(const std::string& group, const std::string& name, const std::vector<long>& values) {
  write_array(group, name, H5T_STD_I64LE, H5T_NATIVE_LONG, values.data(), values.size());
}

void Hdf5File::attribute(const std::string& group, const std::string& name, double value) {
  const hid_t g = open_group(group);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  H5Sclose(space);
  H5Gclose(g);
  require(status, "attribute " + group + "@" + name);
}

void Hdf5File::attribute(const std::string& group, const std::string& name, const std::string& value) {
  const hid_t g = open_group(group);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Gclose(g);
  require(status, "attribute " + group + "@" + name);
}

void Hdf5File::close() {
  if (file_ < 0) return;
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  require(status, "closing " + path_);
  OutputDirectory::publish(path_);
}

}  // namespace studies
