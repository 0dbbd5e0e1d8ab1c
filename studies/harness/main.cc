// rbc-study: the command line of the verification harness (docs/architecture.md, "What users do").
//   rbc-study list
//   rbc-study params STUDY [--quick] [--prm]
//   rbc-study run STUDY [--set name=value ...] [--prm FILE] [--output DIR] [--threads N] [--quick]
//                 [--no-plots] [--checkpoint-interval S] [--restart DIR]
//   rbc-study bench [options of run]     (the same as: rbc-study run bench ...)
// Exit codes: 0 success, every check passed; 2 bad input (nothing written); 3 the run became
// unstable; 4 a check failed (after every result was written); 5 the file system refused a write
// (no space, a quota, a permission, an I/O error: the file and the reason named, the checkpoints
// kept, no half-written file left); 6 a plot script failed (the results and the verdict complete);
// 128 + the signal when stopped by SIGINT or SIGTERM (after writing a checkpoint); 1 anything else.
#include <omp.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <iostream>
#include <string>
#include <vector>

#include "studies/harness/checkpoint.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/plots.h"
#include "studies/harness/provenance.h"
#include "reference_fem/channel_flow.h"
#include "sph/simulation.h"
#include "studies/harness/study.h"

namespace {

constexpr int exit_bad_input = 2;
constexpr int exit_unstable = 3;
constexpr int exit_check_failed = 4;
constexpr int exit_file_system = 5;
constexpr int exit_plot_failed = 6;

void print_usage(std::ostream& out) {
  out << "usage:\n"
         "  rbc-study list                       the studies there are, one line each\n"
         "  rbc-study params STUDY [--quick] [--prm]\n"
         "                                       every parameter: default, unit, meaning, allowed values\n"
         "                                       (--prm: as a parameter file to edit and pass back)\n"
         "  rbc-study run STUDY [options]        run a study\n"
         "  rbc-study bench [options]            throughput of the SPH step (the study 'bench')\n"
         "  rbc-study --version                  the code's version (git describe of its source)\n"
         "options of run (a value after its option, or joined to it: --output=DIR):\n"
         "  --set name=value    override a parameter (repeatable; also --set \"a=1\" --set \"b=2\")\n"
         "  --prm FILE          read parameters from a file of 'set name = value' lines\n"
         "  --output DIR        results folder (default: results/STUDY)\n"
         "  --threads N         OpenMP threads (default: all cores)\n"
         "  --quick             the study's quick variant (coarser, shorter)\n"
         "  --no-plots          do not run the study's plot script (postprocess/plot_STUDY.py)\n"
         "  --checkpoint-interval S\n"
         "                      wall-clock seconds between checkpoints of a study that can restart\n"
         "                      (default 300; 0: only when stopped and at the end of each run)\n"
         "  --restart DIR       continue the stopped run whose results folder is DIR, from its\n"
         "                      checkpoints (its study, variant and parameters are read from there)\n"
         "  --set check.NAME=V  tighten or relax the bound of one of the study's checks (listed by params)\n"
         "exit codes: 0 success, every check passed; 2 bad input (nothing written); 3 the run became\n"
         "            unstable; 4 a check failed (every result written); 5 a file could not be written\n"
         "            (no space, quota, permission, I/O error; the checkpoints kept); 6 a plot script failed\n"
         "            (the results complete); 130/143 stopped by SIGINT/SIGTERM after writing a checkpoint\n";
}

// The names of the studies that answer yes, comma-separated.
template <class Predicate>
std::string studies_that(Predicate predicate) {
  std::string names;
  for (const auto& study : studies::all_studies())
    if (predicate(*study)) names += (names.empty() ? "" : ", ") + study->name();
  return names;
}

struct Command {
  std::string line;  // as typed, for the results' provenance
  std::string verb, study, output, prm, restart;
  std::vector<std::string> assignments;
  int threads = 0;
  double checkpoint_interval = 300.0;
  bool quick = false, prm_format = false, plots = true;
};

Command parse(int argc, char** argv) {
  Command c;
  std::vector<std::string> args(argv + 1, argv + argc);
  c.line = "rbc-study";
  for (const std::string& a : args)
    c.line += " " + (a.find_first_of(" \t'\"\\$;&|<>*?") == std::string::npos ? a : "'" + a + "'");
  if (args.empty()) throw studies::InputError("no command given; allowed: list, params, run, bench (see --help)");
  c.verb = args[0];
  std::size_t k = 1;
  if (c.verb == "bench") {  // rbc-study bench [options] = rbc-study run bench [options]
    c.verb = "run";
    c.study = "bench";
  } else if (c.verb == "params" || c.verb == "run") {
    if (args.size() < 2 || args[1].rfind("--", 0) == 0)
      throw studies::InputError("'" + c.verb + "' needs a study name; see 'rbc-study list'");
    c.study = args[1];
    k = 2;
  } else if (c.verb != "list") {
    throw studies::InputError("unknown command '" + c.verb + "'; allowed: list, params, run, bench");
  }
  // An option's value follows it (--output DIR) or is joined to it (--output=DIR).
  std::vector<std::string> words(args.begin(), args.begin() + static_cast<long>(k));
  std::vector<bool> joined(k, false);  // whether the word is an option whose value was joined to it
  for (std::size_t j = k; j < args.size(); ++j) {
    const std::size_t equals = args[j].find('=');
    const bool split = args[j].rfind("--", 0) == 0 && equals != std::string::npos;
    words.push_back(split ? args[j].substr(0, equals) : args[j]);
    joined.push_back(split);
    if (split) words.push_back(args[j].substr(equals + 1)), joined.push_back(false);
  }
  auto value = [&](const std::string& option) -> std::string {
    if (k + 1 >= words.size()) throw studies::InputError("option " + option + " needs a value");
    return words[++k];
  };
  auto flag = [&](const std::string& option) {
    if (joined[k]) throw studies::InputError("option " + option + " = '" + words[k + 1] + "': it takes no value");
    return true;
  };
  for (; k < words.size(); ++k) {
    const std::string& a = words[k];
    if (a == "--quick") c.quick = flag(a);
    else if (a == "--no-plots" && c.verb == "run") c.plots = !flag(a);
    else if (a == "--set" && c.verb == "run") c.assignments.push_back(value(a));
    else if (a == "--prm" && c.verb == "params") c.prm_format = flag(a);
    else if (a == "--prm" && c.verb == "run") c.prm = value(a);
    else if (a == "--output" && c.verb == "run") c.output = value(a);
    else if (a == "--restart" && c.verb == "run") c.restart = value(a);
    else if (a == "--checkpoint-interval" && c.verb == "run") {
      const std::string v = value(a);
      char* end = nullptr;
      const double s = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(s >= 0.0 && s <= 1e9))
        throw studies::InputError("option --checkpoint-interval = '" + v + "': allowed: seconds, 0 <= S <= 1e9");
      c.checkpoint_interval = s;
    }
    else if (a == "--threads" && c.verb == "run") {
      const std::string v = value(a);
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 1024)
        throw studies::InputError("option --threads = '" + v + "': allowed: a whole number from 1 to 1024");
      c.threads = static_cast<int>(n);
    } else
      throw studies::InputError("unknown option '" + a + "' for '" + c.verb + "' (see --help)");
  }
  return c;
}

// The command that continues a stopped run from its checkpoints.
std::string restart_command(const Command& c, const studies::Study& study, const studies::RunContext& context) {
  return (context.ranks > 1 ? "mpirun -np " + std::to_string(context.ranks) + " " : std::string()) +
         "rbc-study run " + study.name() + " --restart " + context.output_directory +
         (c.threads > 0 ? " --threads " + std::to_string(c.threads) : std::string());
}

int run_study(const Command& c, const studies::Study& study, const studies::ParameterSet& parameters, bool quick,
              studies::RunContext& context);
void report_file_system_fault(const std::system_error& e, const Command& c, const studies::Study& study,
                              const studies::RunContext& context);

int run(const Command& c) {
  if (c.verb == "list") {
    for (const auto& study : studies::all_studies())
      std::cout << study->name() << "  " << study->summary() << "\n";
    return 0;
  }
  const studies::Study& study = studies::find_study(c.study);
  // A restart repeats the stopped run's command, kept beside its checkpoints.
  studies::CheckpointedCommand stopped;
  bool quick = c.quick;
  if (!c.restart.empty()) {
    if (!study.restartable())
      throw studies::InputError("--restart: study '" + study.name() +
                                "' keeps no checkpoints; allowed: the studies that can restart (" +
                                studies_that([](const studies::Study& s) { return s.restartable(); }) + ")");
    if (!c.output.empty() && c.output != c.restart)
      throw studies::InputError("--restart '" + c.restart + "' with --output '" + c.output +
                                "': a restart writes into the stopped run's folder; leave out --output");
    stopped = studies::read_checkpointed_command(c.restart);
    if (stopped.study != study.name())
      throw studies::InputError("--restart '" + c.restart + "': the stopped run is of study '" + stopped.study +
                                "', not '" + study.name() + "'");
    if (c.quick && !stopped.quick)
      throw studies::InputError("--restart '" + c.restart + "' with --quick: the stopped run was the full variant");
    quick = stopped.quick;
  }
  studies::ParameterSet parameters;
  study.declare_parameters(parameters, quick);
  if (c.verb == "params") {
    if (c.prm_format) parameters.print_prm(std::cout);
    else parameters.print_table(std::cout);
    return 0;
  }
  for (const auto& [name, value] : stopped.parameters) parameters.set(name, value);
  if (!c.prm.empty()) parameters.read_prm(c.prm);
  for (const auto& assignment : c.assignments) parameters.set_assignment(assignment);
  if (!c.restart.empty()) studies::require_same_parameters(parameters, stopped, c.restart);
  if (c.threads > 0) omp_set_num_threads(c.threads);
  study.validate(parameters);
  if (!study.distributed() && reference_fem::MpiSession::size() > 1)
    throw studies::InputError("study '" + study.name() + "' runs on one MPI rank; started on " +
                              std::to_string(reference_fem::MpiSession::size()) +
                              " (the studies that run on several ranks: " +
                              studies_that([](const studies::Study& s) { return s.distributed(); }) + ")");
  studies::RunContext context;
  context.rank = reference_fem::MpiSession::rank();
  context.ranks = reference_fem::MpiSession::size();
  context.command = (context.ranks > 1 ? "mpirun -np " + std::to_string(context.ranks) + " " : std::string()) + c.line;
  context.output_directory = !c.restart.empty() ? c.restart : c.output.empty() ? "results/" + study.name() : c.output;
  context.threads = c.threads;
  context.quick = quick;
  context.checkpoints.interval = c.checkpoint_interval;
  context.checkpoints.restart = !c.restart.empty();
  context.earlier_wall_times = stopped.stopped_wall_times;
  context.checkpoints.study = study.name();
  studies::check_output_directory_writable(context.output_directory);
  try {
    return run_study(c, study, parameters, quick, context);
  } catch (const std::system_error& e) {
    // The file system refused a write (std::filesystem's errors are system errors too).
    report_file_system_fault(e, c, study, context);
    return exit_file_system;
  }
}

// What a refused write leaves and how to go on: the file and the system's reason, the files kept,
// and the command that continues once the fault is removed. The file cut short is removed.
void report_file_system_fault(const std::system_error& e, const Command& c, const studies::Study& study,
                              const studies::RunContext& context) {
  studies::remove_partial_files(context.output_directory);
  const std::string prefix = context.ranks > 1 ? "rbc-study (rank " + std::to_string(context.rank) + "): " : "rbc-study: ";
  std::cerr << "\n" << prefix << e.what() << "\n";
  if (context.rank != 0) return;  // what is kept and how to go on: said once, by rank 0
  std::error_code error;
  const bool can_restart = study.restartable() &&
                           std::filesystem::exists(context.output_directory + "/checkpoints/command.json", error);
  if (can_restart) {
    std::cerr << prefix << "kept: every file written before, and in " << context.output_directory
              << "/checkpoints the last complete checkpoint of each run\n"
              << prefix << "once the fault is removed (space freed, permission given), continue with: "
              << restart_command(c, study, context) << "\n";
  } else {
    std::cerr << prefix << "kept: every file written before in " << context.output_directory
              << "; once the fault is removed (space freed, permission given), run the study again\n";
  }
}

int run_study(const Command& c, const studies::Study& study, const studies::ParameterSet& parameters, bool quick,
              studies::RunContext& context) {
  // Rank 0 clears what a killed run left and, starting afresh, the old checkpoints; the other
  // ranks wait for it before they write theirs.
  if (context.rank == 0) {
    studies::remove_partial_files(context.output_directory);
    if (study.restartable() && c.restart.empty()) {
      studies::CheckpointedCommand command{study.name(), quick, {}, {}};
      for (const auto& p : parameters.all()) command.parameters[p.name] = p.value;
      studies::begin_checkpointed_run(studies::OutputDirectory(context.output_directory), command);
    }
  }
  reference_fem::MpiSession::barrier();
  if (study.restartable()) studies::install_stop_handlers();
  std::vector<studies::Check> checks;
  try {
    checks = study.run(parameters, context);
  } catch (const studies::Interrupted& e) {
    if (context.rank == 0) {
      studies::record_stopped_invocation(
          context.output_directory,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - context.started).count());
      std::cerr << "\nrbc-study: " << e.what() << "\n"
                << "rbc-study: continue with: "
                << restart_command(c, study, context) << "\n";
    }
    return 128 + e.signal();
  }
  if (context.rank != 0) return 0;
  const bool plots_failed = c.plots && studies::make_plots(study, context.output_directory) == studies::Plots::failed;
  studies::print_verdict(std::cout, checks);
  const std::size_t failed = studies::failures(checks);
  if (failed > 0) {
    std::cerr << "\nrbc-study: " << failed << " of " << checks.size() << " checks failed (tables/checks.txt in "
              << context.output_directory << "):\n";
    for (const studies::Check& check : checks)
      if (!check.passed()) std::cerr << "  " << check.statement() << "\n";
    return exit_check_failed;
  }
  if (plots_failed) {
    std::cerr << "\nrbc-study: the plot script failed (its message above); the results and the verdict are complete\n";
    return exit_plot_failed;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  reference_fem::MpiSession mpi(argc, argv);  // deal.II is linked: MPI for every run (docs/architecture.md)
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk,
  // instead of ending the process.
  std::signal(SIGXFSZ, SIG_IGN);
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--version") == 0) {
      std::cout << "rbc-study " << studies::code_version() << "\n";
      return 0;
    }
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      print_usage(std::cout);
      return 0;
    }
  }
  try {
    return run(parse(argc, argv));
  } catch (const studies::InputError& e) {
    std::cerr << "rbc-study: bad input: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const studies::PlotsFailed& e) {
    std::cerr << "\nrbc-study: " << e.what() << "\n";
    return exit_plot_failed;
  } catch (const reference_fem::SolverFailure& e) {
    std::cerr << "\nrbc-study: the solver failed: " << e.what() << "\n";
    return exit_unstable;
  } catch (const sph::InstabilityError& e) {
    std::cerr << "\nrbc-study: " << e.what() << "\n"
              << "rbc-study: the snapshots written before this point are kept\n";
    return exit_unstable;
  } catch (const std::exception& e) {
    std::cerr << "\nrbc-study: error: " << e.what() << "\n";
    return 1;
  }
}
