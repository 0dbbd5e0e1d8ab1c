// The plots of a study: after a run, its script in postprocess/ (Study::plot_script,
// plot_STUDY.py by default) is run on the results folder when Debian's python3 has matplotlib and
// h5py; otherwise the command to make them is printed. A failing plot never fails the study: its
// results are written.
#pragma once

#include <string>

namespace studies {

class Study;

// The path of a study's plot script, or "" if it has none. The postprocess/ folder is the source
// tree's (RBC_POSTPROCESS_DIR at build time), or the environment's RBC_POSTPROCESS_DIR.
std::string plot_script_path(const Study& study);

// Runs the study's plot script on the folder, or says how to; returns whether plots were made.
bool make_plots(const Study& study, const std::string& output_directory);

}  // namespace studies
