// A study's output folder. Every file is written under a temporary name and renamed into place,
// so that no reader ever sees a half-written file. A write the file system refuses (no space, a
// quota, a permission, an I/O error) throws std::system_error: its code is the system's reason
// and its message names the file (docs/architecture.md, "Faults").
#pragma once

#include <string>
#include <system_error>

namespace studies {

class OutputDirectory {
 public:
  // Creates the folder (and its parents) and checks that a file can be written in it; throws
  // InputError saying which folder and why otherwise.
  explicit OutputDirectory(const std::string& path);

  const std::string& root() const { return root_; }
  // The full path of a file in the folder; creates its sub-folders. Throws std::system_error when
  // the folder itself has gone since (removed while the study ran).
  std::string file(const std::string& relative) const;
  // The temporary name to write `final_path` under, and the rename that publishes it.
  static std::string temporary(const std::string& final_path);
  static void publish(const std::string& final_path);
  // Writes `content` to `path` under its temporary name and renames it into place; throws
  // std::system_error naming the file. `durable`: forced to the disk (fsync) before the rename, for
  // the files a restart after a crash of the machine needs.
  static void write_file(const std::string& path, const std::string& content, bool durable = false);
  // The first half of write_file: the content under the temporary name, to be published.
  static void write_temporary(const std::string& path, const std::string& content, bool durable);
  void write_text(const std::string& relative, const std::string& content, bool durable = false) const;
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

// The error a refused write throws: "cannot ACTION 'FILE': REASON", with the system's error
// number (errno; EIO where the library that failed set none).
std::system_error file_system_error(const std::string& action, const std::string& file, int error_number);

// Forces a written file (or a folder's entries, after a rename in it) to the disk.
void sync_to_disk(const std::string& path);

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
