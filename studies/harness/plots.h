// The plots of a study: after a run, its script in postprocess/ (Study::plot_script,
// plot_STUDY.py by default) is run on the results folder when Debian's python3 has matplotlib and
// h5py; otherwise the command to make them is printed. A failing plot script leaves the results
// whole and is reported by the exit status (rbc-study's 6), never hidden under success.
#pragma once

#include <stdexcept>
#include <string>

namespace studies {

class Study;

// The path of a study's plot script, or "" if it has none. The postprocess/ folder is the source
// tree's (RBC_POSTPROCESS_DIR at build time), or the environment's RBC_POSTPROCESS_DIR.
std::string plot_script_path(const Study& study);

enum class Plots { made, not_made, failed };  // not_made: no script, or python3 lacks its modules

// Runs the study's plot script on the folder, or says how to. A failed script's half-written
// files (*.part) are removed.
Plots make_plots(const Study& study, const std::string& output_directory);

// A study that runs others (verify) whose plot scripts failed while every check passed.
class PlotsFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace studies
