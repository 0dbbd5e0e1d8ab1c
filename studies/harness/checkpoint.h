// Checkpoints and restart. A study whose runs can be continued (Study::restartable)
// keeps, for each of its runs, a checkpoint file OUTPUT/checkpoints/TAG.h5: the simulation's state
// (sph::SimulationState) and what the run has recorded so far (RunRecord). It is written every
// `interval` seconds of wall time, when the process is asked to stop (SIGINT, SIGTERM; the run
// then ends with Interrupted) and when the run ends. Each file is written under a temporary name,
// forced to the disk and renamed, so a run killed outright (SIGKILL), or a machine that goes down,
// loses at most one interval.
//
// Checkpoints defend themselves (docs/architecture.md, "Faults"): each file opens with a header
// (the format, the code version, the study and the run, its length and a CRC-64 of the rest), and
// a file cut short, damaged, of another study or of another format is refused by name. Two
// generations are kept, TAG.h5 and TAG.previous.h5: a restart whose newest checkpoint is refused
// continues from the one before.
//
// `rbc-study run STUDY --restart DIR` reads the study, its variant and its parameters from
// DIR/checkpoints/command.json and restores every run from its checkpoint: a finished run is not
// run again; an unfinished one continues from its checkpoint, bit for bit as it would have gone on
// without the stop (the same thread count; 1 and 2 threads agree bitwise anyway). The checkpoints
// are removed once the study has written its results.
#pragma once

#include <csignal>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "studies/harness/output_directory.h"
#include "studies/harness/parameters.h"
#include "sph/simulation.h"

namespace studies {

// What a run has recorded so far, as named arrays and numbers; each study says how its own
// results map onto it.
struct RunRecord {
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, double> numbers;
  double number(const std::string& name) const;                     // throws if missing
  const std::vector<double>& array(const std::string& name) const;  // throws if missing
};

// One checkpoint file: the state, the record, whether the run had ended, and whose it is.
struct Checkpoint {
  sph::SimulationState state;
  RunRecord record;
  bool finished = false;
  std::string study, run;      // the study and the run (its tag) that wrote it
  std::string code_version;    // of the rbc-study that wrote it (read back; written as this build's)
};

// A checkpoint that cannot be used: cut short, damaged, not a checkpoint, or of another study or
// format. The message names the file and says which.
class CheckpointRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `path` (the one it replaces kept as previous_checkpoint(path)); throws std::system_error
// naming the file when the file system refuses, leaving the generations there were.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);
// Reads and verifies `path`; throws CheckpointRefused. `study`: the study it must be of (any if empty).
Checkpoint read_checkpoint(const std::string& path, const std::string& study = "");
std::string previous_checkpoint(const std::string& path);  // TAG.h5 -> TAG.previous.h5

// The run was asked to stop (SIGINT or SIGTERM) and its checkpoint is written.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }  // SIGINT or SIGTERM

 private:
  int signal_;
};

// SIGINT and SIGTERM set a flag that the runs test after every step; a second signal ends the
// process at once (the default action).
void install_stop_handlers();
int stop_signal();  // 0 until a stop is requested, then the signal

struct CheckpointSettings {
  double interval = 300.0;  // s of wall time between checkpoints (0: only at a stop and a run's end)
  bool restart = false;     // continue from the checkpoints in the output folder
  std::string study;        // the study whose runs these are (written in, and required of, each file)
};

class Checkpoints {
 public:
  Checkpoints(const OutputDirectory& out, const CheckpointSettings& settings);

  enum class Restored { nothing, unfinished, finished };
  // Restores run `tag` from its checkpoint when restarting and there is one: the simulation (of
  // the same scene) and the record. The newest checkpoint, or if it is refused the previous one
  // (said on stderr); InputError naming both when neither can be used.
  Restored restore(const std::string& tag, sph::Simulation& simulation, RunRecord& record) const;
  // After every step of run `tag`: writes its checkpoint when the interval has passed, or when a
  // stop is requested, and then throws Interrupted. `record` is called only when writing.
  void after_step(const std::string& tag, const sph::Simulation& simulation,
                  const std::function<RunRecord()>& record);
  // The run has ended: its last checkpoint, so that a restart does not run it again.
  void finish(const std::string& tag, const sph::Simulation& simulation, const RunRecord& record);
  // Every run has ended and the study's results are written: the checkpoints go.
  void remove_all() const;

 private:
  std::string path(const std::string& tag) const;
  void write(const std::string& tag, const sph::Simulation& simulation, const RunRecord& record, bool finished);

  OutputDirectory out_;
  CheckpointSettings settings_;
  double last_write_ = 0.0;  // steady clock, s
};

// The command a restart repeats, kept in OUTPUT/checkpoints/command.json: written when a
// restartable study starts afresh (old checkpoints removed first), read by --restart.
struct CheckpointedCommand {
  std::string study;
  bool quick = false;
  std::map<std::string, std::string> parameters;
  // The wall-clock seconds of each invocation a signal stopped, oldest first: a restarted study's
  // wall time is theirs and its own (its summary's provenance).
  std::vector<double> stopped_wall_times;
};
void begin_checkpointed_run(const OutputDirectory& out, const CheckpointedCommand& command);
// Throws InputError when `directory` holds no checkpointed command.
CheckpointedCommand read_checkpointed_command(const std::string& directory);
// Adds the wall time of an invocation stopped by a signal to the checkpointed command.
void record_stopped_invocation(const std::string& directory, double wall_time);
// Throws InputError naming the first parameter whose value differs from the checkpointed run's.
void require_same_parameters(const ParameterSet& parameters, const CheckpointedCommand& command,
                             const std::string& directory);

}  // namespace studies
