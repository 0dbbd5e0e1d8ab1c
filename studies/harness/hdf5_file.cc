#include "studies/harness/hdf5_file.h"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "studies/harness/output_directory.h"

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

Hdf5File::Hdf5File(Hdf5File&& other) noexcept : path_(std::move(other.path_)), file_(other.file_) {
  other.file_ = -1;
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

void Hdf5File::scalar_attribute(const std::string& group, const std::string& name, long long file_type,
                                long long memory_type, const void* data) {
  const hid_t g = open_group(group);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(a, memory_type, data);
  H5Aclose(a);
  H5Sclose(space);
  H5Gclose(g);
  require(status, "attribute " + group + "@" + name);
}

void Hdf5File::attribute(const std::string& group, const std::string& name, double value) {
  scalar_attribute(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::integer_attribute(const std::string& group, const std::string& name, long value) {
  scalar_attribute(group, name, H5T_STD_I64LE, H5T_NATIVE_LONG, &value);
}

// Text as a variable-length UTF-8 string, the form h5py returns as `str` (and NetCDF-4 writes).
void Hdf5File::attribute(const std::string& group, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const char* text = value.c_str();
  try {
    scalar_attribute(group, name, type, type, &text);
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

void Hdf5File::close() {
  if (file_ < 0) return;
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  require(status, "closing " + path_);
  OutputDirectory::publish(path_);
}

Hdf5Reader::Hdf5Reader(const std::string& path) : path_(path) {
  // Without the library's own error printout: a missing or broken file is reported by the exception.
  H5E_auto2_t printer = nullptr;
  void* printer_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &printer, &printer_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5Eset_auto2(H5E_DEFAULT, printer, printer_data);
  if (file_ < 0) throw std::runtime_error("HDF5: cannot open '" + path + "' for reading");
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool Hdf5Reader::exists(const std::string& path) const {
  // H5Lexists needs every level above the last to exist: test them in turn.
  std::size_t end = 0;
  while (end != std::string::npos) {
    end = path.find('/', end + 1);
    if (H5Lexists(file_, path.substr(0, end).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

namespace {
template <class T>
std::vector<T> read_dataset(long long file, const std::string& file_name, const std::string& path, hid_t memory_type,
                            H5T_class_t expected) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("HDF5: no dataset '" + path + "' in '" + file_name + "'");
  const hid_t type = H5Dget_type(set);
  const bool right_class = H5Tget_class(type) == expected;
  H5Tclose(type);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<T> values(n > 0 ? std::size_t(n) : 0);
  const herr_t status =
      right_class ? H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) : herr_t(-1);
  H5Sclose(space);
  H5Dclose(set);
  if (n < 0 || status < 0) throw std::runtime_error("HDF5: cannot read '" + path + "' in '" + file_name + "'");
  return values;
}

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}
herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}
}  // namespace

std::vector<double> Hdf5Reader::reals(const std::string& dataset) const {
  return read_dataset<double>(file_, path_, dataset, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}

std::vector<long> Hdf5Reader::integers(const std::string& dataset) const {
  return read_dataset<long>(file_, path_, dataset, H5T_NATIVE_LONG, H5T_INTEGER);
}

double Hdf5Reader::real_attribute(const std::string& group, const std::string& name) const {
  double value = 0.0;
  const hid_t a = H5Aopen_by_name(file_, group.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = a < 0 ? herr_t(-1) : H5Aread(a, H5T_NATIVE_DOUBLE, &value);
  if (a >= 0) H5Aclose(a);
  if (status < 0) throw std::runtime_error("HDF5: no attribute " + group + "@" + name + " in '" + path_ + "'");
  return value;
}

std::string Hdf5Reader::text_attribute(const std::string& group, const std::string& name) const {
  const hid_t a = H5Aopen_by_name(file_, group.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("HDF5: no attribute " + group + "@" + name + " in '" + path_ + "'");
  const hid_t type = H5Aget_type(a);
  std::string value;
  herr_t status = -1;
  if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) {
    // Read in the file's own string type (its character set), then freed by the library.
    char* text = nullptr;
    status = H5Aread(a, type, &text);
    if (status >= 0 && text) value = text;
    if (text) H5free_memory(text);
  } else if (H5Tget_class(type) == H5T_STRING) {  // fixed-length, as files written before
    std::vector<char> buffer(H5Tget_size(type) + 1, '\0');
    status = H5Aread(a, type, buffer.data());
    value = buffer.data();
  }
  H5Tclose(type);
  H5Aclose(a);
  if (status < 0) throw std::runtime_error("HDF5: cannot read attribute " + group + "@" + name + " in '" + path_ + "'");
  return value;
}

std::vector<std::string> Hdf5Reader::datasets(const std::string& group) const {
  std::vector<std::string> names, sets;
  const hid_t g = H5Gopen2(file_, group.c_str(), H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("HDF5: no group '" + group + "' in '" + path_ + "'");
  H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names);
  for (const std::string& name : names) {
    const hid_t object = H5Oopen(g, name.c_str(), H5P_DEFAULT);
    if (object < 0) continue;
    if (H5Iget_type(object) == H5I_DATASET) sets.push_back(name);
    H5Oclose(object);
  }
  H5Gclose(g);
  return sets;
}

std::vector<std::string> Hdf5Reader::attributes(const std::string& group) const {
  std::vector<std::string> names;
  const hid_t g = H5Oopen(file_, group.c_str(), H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("HDF5: no group '" + group + "' in '" + path_ + "'");
  H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &names);
  H5Oclose(g);
  return names;
}

}  // namespace studies
