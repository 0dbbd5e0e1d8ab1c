// Where a result came from, and the head every summary.json starts with: the study, its variant,
// the threads and ranks it ran on, every parameter as its type (numbers as numbers, lists as
// arrays, flags as booleans), and the provenance: the command that made it, the code's version
// (`git describe` at the build), the machine, and the wall time from the start of the run to the
// summary. The tables of docs/verification/ are generated
// from these (postprocess/verification_tables.py), each saying the command, commit and machine
// it came from.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "studies/harness/hdf5_file.h"
#include "studies/harness/parameters.h"

namespace studies {

class OutputDirectory;
class Study;
struct RunContext;

// `git describe --always --dirty` of the source tree the binary was built from, or "unknown".
std::string code_version();
// The processor model, the number of cores and the operating system, in one line.
std::string machine_description();
// Every parameter's value as its type.
nlohmann::json parameters_json(const ParameterSet& parameters);
nlohmann::json summary_head(const Study& study, const ParameterSet& parameters, const RunContext& context);
// The study's results.h5, opened with the same head as attributes of its root group: `study`,
// `quick`, `threads`, `ranks`, `parameters` (summary.json's, as JSON text), `command`,
// `code_version` and `machine`.
Hdf5File results_file(const OutputDirectory& out, const Study& study, const ParameterSet& parameters,
                      const RunContext& context);

}  // namespace studies
