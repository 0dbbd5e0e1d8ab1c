#include "studies/harness/plots.h"

#include "studies/harness/output_directory.h"
#include "studies/harness/study.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

namespace studies {

namespace {
const char* const python = "/usr/bin/python3";  // Debian's, with python3-matplotlib and python3-h5py

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string plot_script_path(const Study& study) {
  // RBC_POSTPROCESS_DIR from the environment; else the source tree's postprocess/ the command was
  // built from; else, installed, PREFIX/share/rbc-sph/postprocess beside PREFIX/bin/rbc-study.
  std::vector<std::filesystem::path> folders;
  if (const char* from_environment = std::getenv("RBC_POSTPROCESS_DIR")) folders.emplace_back(from_environment);
  else {
    folders.emplace_back(RBC_POSTPROCESS_DIR);
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) folders.push_back(executable.parent_path().parent_path() / "share" / "rbc-sph" / "postprocess");
  }
  for (const std::filesystem::path& folder : folders) {
    const std::filesystem::path script = folder / study.plot_script();
    if (std::filesystem::exists(script)) return script.string();
  }
  return std::string();
}

Plots make_plots(const Study& study, const std::string& output_directory) {
  const std::string script = plot_script_path(study);
  if (script.empty()) return Plots::not_made;
  const std::string command = std::string(python) + " " + quoted(script) + " " + quoted(output_directory);
  const std::string check = std::string(python) + " -c 'import matplotlib, h5py' > /dev/null 2>&1";
  if (std::system(check.c_str()) != 0) {
    std::cout << "plots: not made (Debian's python3 with python3-matplotlib and python3-h5py is needed: bash "
                 "scripts/install-dependencies.sh); to make them: "
              << command << "\n";
    return Plots::not_made;
  }
  std::cout.flush();
  if (std::system(command.c_str()) != 0) {
    remove_partial_files(output_directory);
    std::cout.flush();
    std::cerr << "plots: the plot script failed (the results are complete); to retry: " << command << "\n";
    return Plots::failed;
  }
  return Plots::made;
}

}  // namespace studies
