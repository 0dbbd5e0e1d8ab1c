// A small writer for results.h5 over the HDF5 C library (the OpenMPI build that deal.II links;
// architecture.md, Debian pitfalls). Groups are paths like "poiseuille/n040/t0"; the file is
// written under a temporary name and renamed into place by close().
#pragma once

#include <string>
#include <vector>

namespace studies {

class Hdf5File {
 public:
  explicit Hdf5File(const std::string& path);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  // Creates the group and its parents if needed.
  void write(const std::string& group, const std::string& name, const std::vector<double>& values);
  void write(const std::string& group, const std::string& name, const std::vector<long>& values);
  void attribute(const std::string& group, const std::string& name, double value);
  void attribute(const std::string& group, const std::string& name, const std::string& value);
  // Flushes, closes and renames the file into place.
  void close();

 private:
  long long open_group(const std::string& group);
  void write_array(const std::string& group, const std::string& name, long long file_type,
                   long long memory_type, const void* data, std::size_t size);
  std::string path_;
  long long file_ = -1;
};

}  // namespace studies
