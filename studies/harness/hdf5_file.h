// A small writer for results.h5 over the HDF5 C library (the OpenMPI build that deal.II links;
// docs/architecture.md, Debian pitfalls). Groups are paths like "poiseuille/n040/t0"; the file is
// built in memory and written, under a temporary name renamed into place, by close(). A write the
// file system refuses throws std::system_error naming the file, with the system's reason; nothing
// half-written stays.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace studies {

class Hdf5File {
 public:
  // `user_block`: bytes reserved at the file's start for the writer's own header (0, or a power of
  // two from 512; HDF5 and h5py read the file past it).
  explicit Hdf5File(const std::string& path, std::size_t user_block = 0);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  Hdf5File(Hdf5File&& other) noexcept;

  // Creates the group and its parents if needed.
  void write(const std::string& group, const std::string& name, const std::vector<double>& values);
  void write(const std::string& group, const std::string& name, const std::vector<long>& values);
  void attribute(const std::string& group, const std::string& name, double value);
  void integer_attribute(const std::string& group, const std::string& name, long value);
  void attribute(const std::string& group, const std::string& name, const std::string& value);  // UTF-8, variable length
  // Writes the file (OutputDirectory::write_file) and closes it.
  void close();
  // Closes the file and returns its bytes, for the caller to complete and write.
  std::string image();

 private:
  void require(int status, const std::string& what) const;
  long long open_group(const std::string& group);
  void scalar_attribute(const std::string& group, const std::string& name, long long file_type,
                        long long memory_type, const void* data);
  void write_array(const std::string& group, const std::string& name, long long file_type,
                   long long memory_type, const void* data, std::size_t size);
  std::string path_;
  long long file_ = -1;
};

// Reading back what Hdf5File wrote (the checkpoints of studies/harness/checkpoint.h). Paths are like
// "state/x"; a missing file, dataset or attribute, or one of another type, throws
// std::runtime_error naming it.
class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::string& path);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  bool exists(const std::string& path) const;  // a group or dataset
  std::vector<double> reals(const std::string& dataset) const;
  std::vector<long> integers(const std::string& dataset) const;
  double real_attribute(const std::string& group, const std::string& name) const;
  std::string text_attribute(const std::string& group, const std::string& name) const;
  // The names of the datasets in a group, and of its attributes.
  std::vector<std::string> datasets(const std::string& group) const;
  std::vector<std::string> attributes(const std::string& group) const;

 private:
  std::string path_;
  long long file_ = -1;
};

}  // namespace studies
