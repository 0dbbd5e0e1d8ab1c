#include "studies/harness/hdf5_file.h"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "studies/harness/output_directory.h"

namespace studies {

namespace {
// The library's own error printout off while a writer or reader works: a failure is reported by
// the exception, with the system's reason (a full disk is one line, not a stack of forty).
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &printer_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, printer_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t printer_ = nullptr;
  void* data_ = nullptr;
};
}  // namespace

// The file is built in memory (HDF5's core driver, no backing store) and written by
// OutputDirectory::write_file: every system call on the disk is then this code's, and a full disk
// fails one write() with its reason. (A file the library fails to close on a full disk stays in
// its tables, and its closing at exit faults.)
Hdf5File::Hdf5File(const std::string& path, std::size_t user_block) : path_(path) {
  QuietHdf5 quiet;
  const hid_t creation = H5Pcreate(H5P_FILE_CREATE);
  if (user_block > 0) H5Pset_userblock(creation, user_block);
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(access, 1 << 20, 0);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation, access);
  H5Pclose(access);
  H5Pclose(creation);
  if (file_ < 0) throw std::runtime_error("HDF5: cannot create '" + path + "' in memory");
}

// A failed write into the in-memory file: out of memory, or a name written twice.
void Hdf5File::require(int status, const std::string& what) const {
  if (status < 0) throw std::runtime_error("HDF5: cannot write " + what + " into '" + path_ + "'");
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept : path_(std::move(other.path_)), file_(other.file_) {
  other.file_ = -1;
}

Hdf5File::~Hdf5File() {
  // Not closed: the run failed part-way; nothing of it reached the disk.
  if (file_ >= 0) {
    QuietHdf5 quiet;
    H5Fclose(file_);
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
  if (current < 0) throw std::runtime_error("HDF5: cannot make the group '" + group + "' in '" + path_ + "'");
  return current;
}

void Hdf5File::write_array(const std::string& group, const std::string& name, long long file_type,
                           long long memory_type, const void* data, std::size_t size) {
  QuietHdf5 quiet;
  const hid_t g = open_group(group);
  const hsize_t extent = size;
  const hid_t space = H5Screate_simple(1, &extent, nullptr);
  const hid_t set = H5Dcreate2(g, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = set < 0 ? herr_t(-1) : H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  H5Gclose(g);
  require(status, group + "/" + name);
}

void Hdf5File::write(const std::string& group, const std::string& name, const std::vector<double>& values) {
  write_array(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size());
}

void Hdf5File::write(const std::string& group, const std::string& name, const std::vector<long>& values) {
  write_array(group, name, H5T_STD_I64LE, H5T_NATIVE_LONG, values.data(), values.size());
}

void Hdf5File::scalar_attribute(const std::string& group, const std::string& name, long long file_type,
                                long long memory_type, const void* data) {
  QuietHdf5 quiet;
  const hid_t g = open_group(group);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = a < 0 ? herr_t(-1) : H5Awrite(a, memory_type, data);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Gclose(g);
  require(status, "the attribute " + group + "@" + name);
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

std::string Hdf5File::image() {
  if (file_ < 0) throw std::logic_error("HDF5: '" + path_ + "' is closed");
  QuietHdf5 quiet;
  std::string bytes;
  const bool flushed = H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  const ssize_t size = flushed ? H5Fget_file_image(file_, nullptr, 0) : -1;
  if (size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file_, bytes.data(), bytes.size()) != size) bytes.clear();
  }
  H5Fclose(file_);
  file_ = -1;
  if (bytes.empty()) throw std::runtime_error("HDF5: cannot take the image of '" + path_ + "'");
  return bytes;
}

void Hdf5File::close() {
  if (file_ < 0) return;
  OutputDirectory::write_file(path_, image());
}

Hdf5Reader::Hdf5Reader(const std::string& path) : path_(path) {
  QuietHdf5 quiet;  // a missing or broken file is reported by the exception
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("HDF5: cannot open '" + path + "' for reading");
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) {
    QuietHdf5 quiet;
    H5Fclose(file_);
  }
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
