// A study's output folder. Every file is written under a temporary name and renamed into place,
// so that no reader ever sees a half-written file.
#pragma once

#include <string>

namespace studies {

class OutputDirectory {
 public:
  // Creates the folder (and its parents) and checks that a file can be written in it; throws
  // InputError saying which folder and why otherwise.
  explicit OutputDirectory(const std::string& path);

  const std::string& root() const { return root_; }
  // The full path of a file in the folder; creates its sub-folders.
  std::string file(const std::string& relative) const;
  // The temporary name to write `final_path` under, and the rename that publishes it.
  static std::string temporary(const std::string& final_path);
  static void publish(const std::string& final_path);
  void write_text(const std::string& relative, const std::string& content) const;
  // tables/STEM.txt, .md and .tex from any table with text(), markdown() and latex(caption)
  // (studies::Table, reference_fem::ConvergenceTable).
  template <class AnyTable>
  void write_table(const std::string& stem, const AnyTable& table, const std::string& caption) const {
    write_text("tables/" + stem + ".txt", table.text());
    write_text("tables/" + stem + ".md", table.markdown());
    write_text("tables/" + stem + ".tex", table.latex(caption));
  }

 private:
  std::string root_;
};

// "nNNN" (at least three digits): how a run at resolution n is named in the files and the
// results.h5 groups of a study (poiseuille/n040, vtk/sph_n010.vtp).
std::string resolution_tag(long n);

// Removes the temporary files (*.part) a killed run left in the folder and its sub-folders; no
// reader opens them, and the next run would write them anew.
void remove_partial_files(const std::string& path);

// Throws InputError if `path` cannot be created or written, without leaving anything behind
// that did not exist before.
void check_output_directory_writable(const std::string& path);

}  // namespace studies
