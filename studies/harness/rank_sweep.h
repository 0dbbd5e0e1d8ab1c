// A study's independent runs spread over MPI ranks (docs/architecture.md, "Scale
// beyond one machine"). `mpirun -np N rbc-study run STUDY`: every rank makes the same plan (the
// scenes are set up on every rank, which is cheap), deals the runs out the same way, runs its own
// share, and then the ranks exchange what their runs found, so that rank 0 writes the very summary
// one rank would have written (the SPH core gives the same bits on any thread count:
// docs/verification/reliability.md, determinism). Each run writes its own files (snapshots, checkpoints) from the rank that runs it;
// what collects the runs (results.h5, summary.json, tables) is written by rank 0.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/harness/checkpoint.h"
#include "studies/harness/study.h"

namespace studies {

class RankSweep {
 public:
  // Deals the runs out by the longest-processing-time rule: the costliest first, each to the rank
  // with the least work so far (ties: the lower rank, the earlier run). `cost` in any unit
  // (particle-steps, say).
  RankSweep(const std::vector<double>& cost, const RunContext& context);

  std::size_t runs() const { return owner_.size(); }
  int owner(std::size_t run) const { return owner_[run]; }
  bool mine(std::size_t run) const { return owner_[run] == rank_; }
  double my_work() const;  // the costs of this rank's runs: what its progress bar counts

  // Runs `run(k)` for each of this rank's runs k, in order, and returns every run's result, on
  // every rank. On one rank that is all (a run that throws ends the study at once, as without MPI).
  // On several, a run that throws ends its rank's runs; when every rank is done, the failure of the
  // lowest-numbered run is thrown on every rank, as what it was (sph::InstabilityError,
  // Interrupted, InputError, reference_fem::SolverFailure, std::system_error (a refused write);
  // anything else as std::runtime_error),
  // so that every rank ends with the same exit code and message.
  std::vector<nlohmann::json> run(const std::function<nlohmann::json(std::size_t)>& run) const;

 private:
  int rank_ = 0, ranks_ = 1;
  std::vector<int> owner_;
  std::vector<double> cost_;
};

// The progress bar's label of a rank's share: the study's name, and on several ranks which rank.
std::string progress_label(const std::string& study, const RunContext& context);

// A run's record (studies/harness/checkpoint.h) as JSON and back, every double to the bit (RankSweep
// exchanges its results as CBOR).
nlohmann::json to_json(const RunRecord& record);
RunRecord record_from_json(const nlohmann::json& json);

}  // namespace studies
