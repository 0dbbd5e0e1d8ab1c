#include "studies/harness/output_directory.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "studies/harness/input_error.h"

namespace fs = std::filesystem;

namespace studies {

void check_output_directory_writable(const std::string& path) {
  std::error_code error;
  fs::path p(path);
  // Walk up to the first folder that exists: that one must be writable (so the rest can be made).
  fs::path existing = p;
  while (!existing.empty() && !fs::exists(existing, error)) existing = existing.parent_path();
  if (existing.empty()) existing = fs::current_path();
  if (!fs::is_directory(existing, error))
    throw InputError("output folder '" + path + "' cannot be written: '" + existing.string() +
                     "' is not a folder; allowed: a writable folder path");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError("output folder '" + path + "' cannot be written: no write permission in '" +
                     existing.string() + "'; allowed: a writable folder path");
}

OutputDirectory::OutputDirectory(const std::string& path) : root_(path) {
  check_output_directory_writable(path);
  std::error_code error;
  fs::create_directories(path, error);
  if (error)
    throw InputError("output folder '" + path + "' cannot be created: " + error.message());
}

std::system_error file_system_error(const std::string& action, const std::string& file, int error_number) {
  return std::system_error(error_number != 0 ? error_number : EIO, std::generic_category(),
                           "cannot " + action + " '" + file + "'");
}

void sync_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw file_system_error("open", path, errno);
  const int status = ::fsync(fd);
  const int error_number = errno;
  ::close(fd);
  // A folder's fsync is refused by some file systems (EINVAL): its entries are then as durable as
  // that file system makes them.
  if (status != 0 && error_number != EINVAL) throw file_system_error("write to the disk", path, error_number);
}

std::string OutputDirectory::file(const std::string& relative) const {
  const fs::path full = fs::path(root_) / relative;
  std::error_code error;
  // A folder removed while the study runs is a fault, not a place to start again: the files
  // written before are gone with it.
  if (!fs::is_directory(root_, error))
    throw std::system_error(ENOENT, std::generic_category(),
                            "cannot write '" + full.string() + "': the output folder '" + root_ + "' is gone");
  fs::create_directories(full.parent_path(), error);
  if (error) throw std::system_error(error, "cannot create the folder '" + full.parent_path().string() + "'");
  return full.string();
}

std::string OutputDirectory::temporary(const std::string& final_path) {
  return final_path + ".part";
}

void OutputDirectory::publish(const std::string& final_path) {
  std::error_code error;
  fs::rename(temporary(final_path), final_path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary(final_path), ignored);
    throw std::system_error(error, "cannot rename into '" + final_path + "'");
  }
}

void OutputDirectory::write_file(const std::string& path, const std::string& content, bool durable) {
  write_temporary(path, content, durable);
  publish(path);
}

void OutputDirectory::write_temporary(const std::string& path, const std::string& content, bool durable) {
  const std::string part = temporary(path);
  const int fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw file_system_error("write", path, errno);
  std::size_t written = 0;
  int error_number = 0;
  while (written < content.size() && error_number == 0) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n > 0) written += static_cast<std::size_t>(n);
    else if (n < 0 && errno != EINTR) error_number = errno;
  }
  if (error_number == 0 && durable && ::fsync(fd) != 0) error_number = errno;
  if (::close(fd) != 0 && error_number == 0) error_number = errno;
  if (error_number != 0) {
    ::unlink(part.c_str());
    throw file_system_error("write", path, error_number);
  }
}

void OutputDirectory::write_text(const std::string& relative, const std::string& content, bool durable) const {
  write_file(file(relative), content, durable);
}

void remove_partial_files(const std::string& path) {
  std::error_code error;
  if (!fs::is_directory(path, error)) return;
  std::vector<fs::path> partial;
  for (auto it = fs::recursive_directory_iterator(path, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error))
    if (it->is_regular_file(error) && it->path().extension() == ".part") partial.push_back(it->path());
  for (const fs::path& file : partial) fs::remove(file, error);
}

std::string resolution_tag(long n) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "n%03ld", n);
  return buffer;
}

}  // namespace studies
