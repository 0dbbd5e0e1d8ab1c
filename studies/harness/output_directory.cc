#include "studies/harness/output_directory.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>
#include <unistd.h>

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

std::string OutputDirectory::file(const std::string& relative) const {
  const fs::path full = fs::path(root_) / relative;
  fs::create_directories(full.parent_path());
  return full.string();
}

std::string OutputDirectory::temporary(const std::string& final_path) {
  return final_path + ".part";
}

void OutputDirectory::publish(const std::string& final_path) {
  std::error_code error;
  fs::rename(temporary(final_path), final_path, error);
  if (error) throw std::runtime_error("cannot rename into '" + final_path + "': " + error.message());
}

void OutputDirectory::write_text(const std::string& relative, const std::string& content) const {
  const std::string path = file(relative);
  {
    std::ofstream out(temporary(path), std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write '" + temporary(path) + "'");
  }
  publish(path);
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
