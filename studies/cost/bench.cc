// Study `bench`, also `rbc-study bench`: the throughput of the SPH step, in particle-steps
// and pair interactions per second of wall time, for the scenes of the studies at their default
// physics: the fluid-only channel (the Poiseuille scene, square, from 1e3 to 1e6 particles), and the
// thesis's parachute cell (0.5 um, 2065 particles, two phases and a membrane) with explicit and with
// implicit viscosity; each on every thread count asked for. Every figure is the median of repeated
// measurements taken in this one run, so that ratios between them (2 threads over 1, 1e6 particles
// over 1e3) are measured under the same load on a shared machine. The steps measured are those of
// a long run: the Verlet list is rebuilt only when particles have moved half its skin, which at
// these speeds is every few thousand steps, and the stepping between rebuilds is what is timed.
// With `baseline`, another build of rbc-study (a frozen build of another commit,
// scripts/frozen-build.sh) measures every case beside this one, the two alternating, so that the
// gain of a change is a ratio measured on one machine in one run.
#include <fcntl.h>
#include <omp.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>

extern char** environ;

#include "studies/scenes/cell_scene.h"
#include "studies/harness/input_error.h"
#include "studies/harness/memory.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

struct Measurement {
  std::string scene;
  std::size_t particles = 0;
  int threads = 0;
  int copies = 0;  // > 0: that many independent copies of the case stepped at once, one thread each
  bool equal_split = false;  // the threads' ranges equal (schedule(static)), not sized by their speeds
  std::vector<double> particle_steps_per_s, pair_interactions_per_s;
  std::uint64_t steps = 0, pair_interactions = 0;  // summed over the repeats
  double seconds = 0.0;
  // The growth of the resident memory (VmRSS) while the case's simulation was made and took its
  // first steps, per particle (the heap's free pages given back to the system before).
  double resident_bytes_per_particle = 0.0;
  double median_particle_steps_per_s() const { return median(particle_steps_per_s); }
  double median_pair_interactions_per_s() const { return median(pair_interactions_per_s); }
  double ns_per_particle_step() const { return 1e9 / median_particle_steps_per_s(); }
  // One repeat: `steps` steps of each of `stepped` simulations (1, or the copies) in `seconds`,
  // `pairs` pair interactions in all of them.
  void add_repeat(std::uint64_t steps, std::uint64_t pairs, double seconds, int stepped) {
    this->steps += steps;
    pair_interactions += pairs / static_cast<std::uint64_t>(stepped);  // per simulation: comparable across rows
    this->seconds += seconds;
    particle_steps_per_s.push_back(double(stepped) * double(particles) * double(steps) / seconds);
    pair_interactions_per_s.push_back(double(pairs) / seconds);
  }
  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
};

// The scene a measurement steps: a simulation at its defaults.
struct BenchScene {
  std::string name;
  std::size_t nominal_particles = 0;  // what the particle list asked for (0: the scene's own)
};

// The Poiseuille scene at its defaults on a square period with about `particles` particles, with
// the thesis case's p = c^2 rho at every size: from 1e5 particles (a lattice number Re l / dx above
// 4) equation_of_state = auto would take the relative form with shifting, and the sizes would not
// step the same work.
sph::Simulation channel_simulation(std::size_t particles, bool measured_split) {
  ParameterSet p;
  declare_startup_scene_parameters(p, StartupFlowKind::poiseuille);
  p.set("equation_of_state", "absolute");
  StartupScene scene = make_square_startup_scene(StartupFlowKind::poiseuille, particles, p);
  scene.physics.measured_thread_split = measured_split;
  return sph::Simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
}

// The thesis's parachute scene at its defaults (0.5 um), explicit or implicit viscosity (Crank-
// Nicolson, membrane factor 4: the combination measured against the explicit run in docs/verification/cost-and-performance.md).
sph::Simulation parachute_simulation(bool implicit, bool measured_split) {
  ParameterSet p;
  declare_cell_scene_parameters(p, CellSceneKind::parachute, false);
  if (implicit) {
    p.set("viscous_integration", "crank_nicolson");
    p.set("membrane_time_step_factor", "4");
  }
  CellScene scene = make_cell_scene(CellSceneKind::parachute, "thesis", p);
  scene.physics.measured_thread_split = measured_split;
  return sph::Simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain, scene.membrane);
}

// One measurement of a case by a build of rbc-study, this one or the baseline: a fresh `rbc-study
// run bench` of that case alone on `threads` threads, one repeat of `min_time`, in its own process,
// so that both builds step the case from the same start under the same conditions. The process
// gets the environment without MPI's variables, so that it starts as a run of its own.
struct BuildMeasurement {
  double particle_steps_per_s = 0.0;
  std::string code_version;
};

BuildMeasurement measure_build(const std::string& binary, const std::string& scratch, const BenchScene& c,
                               int threads, double min_time) {
  static int invocation = 0;
  const std::string output = scratch + "/run" + std::to_string(invocation++);
  std::vector<std::string> args = {binary, "run", "bench", "--output", output, "--no-plots",
                                   "--set", "scenes=" + c.name, "--set", "thread_counts=" + std::to_string(threads),
                                   "--set", "repeats=1", "--set", "min_time=" + Table::scientific(min_time, 6),
                                   "--set", "independent_copies=false", "--set", "thread_splits=measured"};
  if (c.name == "channel") {
    args.push_back("--set");
    args.push_back("particles=" + std::to_string(c.nominal_particles));
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) {
    const std::string v = *e;
    if (v.rfind("OMPI_", 0) == 0 || v.rfind("PMIX_", 0) == 0 || v.rfind("OPAL_", 0) == 0 || v.rfind("PRTE_", 0) == 0)
      continue;
    env.push_back(*e);
  }
  env.push_back(nullptr);
  const std::string log = output + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error("bench: could not start " + binary + ": " + std::strerror(spawned));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("bench: waiting for " + binary + ": " + std::strerror(errno));
  std::ifstream summary_file(output + "/summary.json");
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) || !summary_file) {
    std::ifstream log_file(log);
    const std::string text((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
    throw std::runtime_error("bench: " + binary + " measuring " + c.name + " on " + std::to_string(threads) +
                             " threads did not finish (" +
                             (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status)) : "killed") +
                             "); its output:\n" + text);
  }
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  return {summary.at("measurements").at(0).at("median_particle_steps_per_s").get<double>(),
          summary.at("provenance").at("code_version").get<std::string>()};
}

// The path of this process's own binary.
std::string own_binary() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("bench: cannot find its own binary (/proc/self/exe): " + error.message());
  return self.string();
}

// A case measured by both builds: each alternation's pair, the order swapped from one to the next.
struct Comparison {
  std::string scene;
  std::size_t particles = 0;
  int threads = 0;
  std::vector<double> this_build, baseline;  // particle-steps/s, one per alternation
  double median_ratio() const {
    std::vector<double> r;
    for (std::size_t k = 0; k < this_build.size(); ++k) r.push_back(this_build[k] / baseline[k]);
    return Measurement::median(r);
  }
};

class BenchStudy : public Study {
 public:
  std::string name() const override { return "bench"; }
  std::string summary() const override {
    return "throughput of the SPH step: particle-steps/s and pair interactions/s, fluid channel 1e3..1e6 "
           "particles and the parachute cell, on 1 and 2 threads (also: rbc-study bench)";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_text("scenes", "channel,parachute,parachute_implicit",
                   "comma-separated scenes to measure: channel (Poiseuille, fluid only, sized by `particles`), "
                   "parachute (thesis cell, explicit viscosity), parachute_implicit (Crank-Nicolson viscosity)");
    p.declare_integer_list("particles", quick ? "1000,10000" : "1000,10000,100000,1000000",
                           "particle counts of the channel scene (about: n x n fluid plus walls)", 100, 4000000);
    p.declare_integer_list("thread_counts", "1,2", "OpenMP thread counts to measure on", 1, 1024);
    p.declare_real("min_time", quick ? "0.2" : "2", "s", "wall time each measurement steps for, at least", 0.0, false,
                   600.0, true);
    p.declare_integer("repeats", quick ? "3" : "5", "measurements per case; the median is reported", 1, 100);
    p.declare_flag("independent_copies", true,
                   "also step as many independent copies of each case as the most threads, one thread each, at once "
                   "(the same steps): what the cores give for work that shares nothing, the ceiling of the speedup on "
                   "this machine at that moment");
    p.declare_text("baseline", "none",
                   "another rbc-study binary to compare this build against, such as a frozen build of another commit "
                   "(scripts/frozen-build.sh): every case on every thread count measured by both, alternately, "
                   "`repeats` times, each measurement a fresh run of that case alone for `min_time`; none: no comparison");
    p.declare_text("thread_splits", "measured",
                   "comma-separated splits of the particle loops over more than one thread to measure: measured "
                   "(ranges sized by the threads' measured speeds, the solver's own, sph/work_partition.h), equal "
                   "(equal ranges, OpenMP's schedule(static))");
  }

  void validate(const ParameterSet& p) const override {
    const std::string baseline = p.text("baseline");
    if (baseline != "none" && (::access(baseline.c_str(), X_OK) != 0 || std::filesystem::is_directory(baseline)))
      throw InputError("parameter 'baseline' = '" + baseline +
                       "': not an executable file; allowed: the path of an rbc-study binary, or none");
    for (const std::string& s : p.text_list("scenes"))
      if (s != "channel" && s != "parachute" && s != "parachute_implicit")
        throw InputError("parameter 'scenes' = '" + p.text("scenes") + "': unknown scene '" + s +
                         "'; allowed: channel, parachute, parachute_implicit");
    const std::vector<std::string> splits = p.text_list("thread_splits");
    for (std::size_t k = 0; k < splits.size(); ++k) {
      if (splits[k] != "measured" && splits[k] != "equal")
        throw InputError("parameter 'thread_splits' = '" + p.text("thread_splits") + "': unknown split '" +
                         splits[k] + "'; allowed: measured, equal");
      if (std::find(splits.begin(), splits.begin() + k, splits[k]) != splits.begin() + k)
        throw InputError("parameter 'thread_splits' = '" + p.text("thread_splits") + "': '" + splits[k] +
                         "' twice; allowed: measured, equal, each at most once");
    }
  }

  // Throughput, not physics: the bench reports and checks nothing.
  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    std::vector<BenchScene> cases;
    for (const std::string& s : p.text_list("scenes")) {
      if (s == "channel")
        for (long n : p.integer_list("particles")) cases.push_back({s, static_cast<std::size_t>(n)});
      else
        cases.push_back({s, 0});
    }
    const std::vector<long> thread_counts = p.integer_list("thread_counts");
    const double min_time = p.real("min_time");
    const int repeats = static_cast<int>(p.integer("repeats"));
    // With independent_copies, each repeat ends with as many copies as the most threads, restored
    // from the same start, stepping the same steps at once, one thread each (nested regions run on
    // one thread).
    const int most_threads = static_cast<int>(*std::max_element(thread_counts.begin(), thread_counts.end()));
    const int copies = p.flag("independent_copies") && most_threads > 1 ? most_threads : 0;
    // The measurements of a case: one per thread count, on more than one thread one per split.
    struct Run {
      int threads;
      bool equal_split;
    };
    std::vector<Run> runs;
    for (long threads : thread_counts) {
      if (threads == 1) runs.push_back({1, false});
      else
        for (const std::string& split : p.text_list("thread_splits"))
          runs.push_back({static_cast<int>(threads), split == "equal"});
    }
    const bool any_equal = std::any_of(runs.begin(), runs.end(), [](const Run& r) { return r.equal_split; });
    const std::size_t per_repeat = runs.size() + (copies > 0 ? 1 : 0);
    Progress progress(double(cases.size() * per_repeat * repeats) * min_time, name());

    // Each case's thread counts (and splits) step the very same stretch of its run, repeat by
    // repeat: from the state the repeat starts at, restored before each, the same number of steps
    // (as many as the first measurement takes in `min_time` in the first repeat). The equal split
    // is a second simulation of the case (the split is chosen with its physics), restored alike.
    // A run's cost per step changes as its flow develops, so a simulation per thread count, each
    // stepping for a time, would compare different steps; alternating within the repeat puts the
    // machine's drifting load on all thread counts alike.
    omp_set_max_active_levels(1);
    std::vector<Measurement> measurements;
    std::vector<std::size_t> case_particles;  // each case's particles
    for (const BenchScene& c : cases) {
      auto make_simulation = [&](bool measured_split) {
        return c.name == "channel" ? channel_simulation(c.nominal_particles, measured_split)
                                   : parachute_simulation(c.name == "parachute_implicit", measured_split);
      };
      omp_set_num_threads(runs.front().threads);
      release_free_memory();  // the earlier cases' pages given back: this case's growth counts whole
      const double resident_before = double(resident_bytes());
      sph::Simulation simulation = make_simulation(true);
      for (int warm_up = 0; warm_up < 3; ++warm_up) one_step(simulation);
      const double particles = double(simulation.particles().size());
      case_particles.push_back(simulation.particles().size());
      const double resident_per_particle = (double(resident_bytes()) - resident_before) / particles;
      std::optional<sph::Simulation> equal_split;  // the case with equal ranges, if asked for
      if (any_equal) equal_split.emplace(make_simulation(false));
      auto simulation_of = [&](bool equal) -> sph::Simulation& { return equal ? *equal_split : simulation; };
      std::vector<sph::Simulation> copy_simulations;
      for (int k = 0; k < copies; ++k) copy_simulations.push_back(make_simulation(true));
      const std::size_t first = measurements.size();
      for (const Run& run : runs)
        measurements.push_back({c.name, simulation.particles().size(), run.threads, 0, run.equal_split, {}, {}, 0, 0,
                                0.0, resident_per_particle});
      if (copies > 0)
        measurements.push_back({c.name, simulation.particles().size(), copies, copies, false, {}, {}, 0, 0, 0.0,
                                resident_per_particle});
      std::uint64_t steps_per_repeat = 0;  // set by the first measurement
      sph::SimulationState start = simulation.state();
      for (int r = 0; r < repeats; ++r) {
        for (std::size_t k = 0; k < runs.size(); ++k) {
          Measurement& m = measurements[first + k];
          omp_set_num_threads(m.threads);
          sph::Simulation& stepped = simulation_of(m.equal_split);
          stepped.restore(start);
          const std::uint64_t steps0 = stepped.steps(), pairs0 = stepped.pair_interactions();
          const auto clock_start = std::chrono::steady_clock::now();
          auto elapsed = [&] {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
          };
          if (steps_per_repeat == 0) {
            while (elapsed() < min_time) one_step(stepped);
            steps_per_repeat = stepped.steps() - steps0;
          } else {
            for (std::uint64_t n = 0; n < steps_per_repeat; ++n) one_step(stepped);
          }
          m.add_repeat(steps_per_repeat, stepped.pair_interactions() - pairs0, elapsed(), 1);
          progress.advance(min_time, c.name + " " + std::to_string(m.particles) + " on " + std::to_string(m.threads) +
                                         (m.equal_split ? ", equal split" : ""));
        }
        if (copies > 0) {
          measure_copies(copy_simulations, start, steps_per_repeat, measurements[first + runs.size()]);
          progress.advance(min_time, c.name + " " + std::to_string(simulation.particles().size()) + ", " +
                                         std::to_string(copies) + " copies");
        }
        // The next repeat goes on from where this one's measurements all ended.
        start = simulation_of(runs.back().equal_split).state();
      }
    }
    progress.finish();
    omp_set_num_threads(context.threads > 0 ? context.threads : omp_get_num_procs());

    // Against the baseline build: each case on each thread count, the two builds alternating,
    // the one that goes first swapped from one alternation to the next.
    std::vector<Comparison> comparisons;
    std::string baseline_version, this_version;
    const std::string baseline = p.text("baseline");
    if (baseline != "none") {
      std::string pattern = (std::filesystem::temp_directory_path() / "rbc-bench-XXXXXX").string();
      if (!::mkdtemp(pattern.data())) throw std::runtime_error("bench: cannot make a scratch folder in /tmp");
      const std::string scratch = pattern, self = own_binary();
      struct RemovedAtEnd {  // the scratch runs go, however the comparison ends
        std::string path;
        ~RemovedAtEnd() {
          std::error_code ignored;
          std::filesystem::remove_all(path, ignored);
        }
      } removed_at_end{scratch};
      Progress compared(double(cases.size() * thread_counts.size() * repeats) * 2.0 * min_time, name() + " baseline");
      for (const BenchScene& c : cases)
        for (long threads : thread_counts) {
          Comparison comparison{c.name, case_particles[&c - cases.data()], static_cast<int>(threads), {}, {}};
          for (int r = 0; r < repeats; ++r) {
            BuildMeasurement mine, theirs;
            if (r % 2 == 0) {
              mine = measure_build(self, scratch, c, int(threads), min_time);
              theirs = measure_build(baseline, scratch, c, int(threads), min_time);
            } else {
              theirs = measure_build(baseline, scratch, c, int(threads), min_time);
              mine = measure_build(self, scratch, c, int(threads), min_time);
            }
            comparison.this_build.push_back(mine.particle_steps_per_s);
            comparison.baseline.push_back(theirs.particle_steps_per_s);
            this_version = mine.code_version;
            baseline_version = theirs.code_version;
            compared.advance(2.0 * min_time, c.name + " " + std::to_string(comparison.particles) + " on " +
                                                 std::to_string(threads) + ", both builds");
          }
          comparisons.push_back(comparison);
        }
      compared.finish();
    }

    nlohmann::json summary = summary_json(*this, p, context, measurements);
    if (!comparisons.empty()) {
      summary["baseline"] = {{"binary", baseline}, {"code_version", baseline_version},
                             {"this_code_version", this_version}};
      for (const Comparison& c : comparisons)
        summary["baseline_comparison"].push_back({{"scene", c.scene},
                                                  {"particles", c.particles},
                                                  {"threads", c.threads},
                                                  {"this_build_particle_steps_per_s", c.this_build},
                                                  {"baseline_particle_steps_per_s", c.baseline},
                                                  {"median_this_build", Measurement::median(c.this_build)},
                                                  {"median_baseline", Measurement::median(c.baseline)},
                                                  {"speedup", c.median_ratio()}});
      summary["baseline_speedup"] = "the median over the alternations of this build's particle-steps/s over the "
                                    "baseline's, each a fresh run of the case alone for min_time, the two builds "
                                    "back to back, the first of them swapped from one alternation to the next";
    }
    out.write_text("summary.json", summary.dump(2) + "\n");
    const Table table = throughput_table(measurements);
    out.write_table("throughput", table, "bench: throughput of the SPH step (medians of repeated measurements)");
    std::cout << table.text() << "\n";
    if (!comparisons.empty()) {
      Table against({"scene", "particles", "threads", "this build [particle-steps/s]", "baseline [particle-steps/s]",
                     "speedup"});
      for (const Comparison& c : comparisons)
        against.add_row({c.scene, std::to_string(c.particles), std::to_string(c.threads),
                         Table::scientific(Measurement::median(c.this_build)),
                         Table::scientific(Measurement::median(c.baseline)), Table::fixed(c.median_ratio(), 2)});
      out.write_table("baseline", against,
                      "bench: this build (" + this_version + ") against the baseline (" + baseline_version +
                          "), medians of alternated measurements");
      std::cout << "against the baseline " << baseline << " (" << baseline_version << "):\n" << against.text() << "\n";
    }
    for (const auto& f : summary["size_flatness"])
      std::cout << f["scene"].get<std::string>() << " on " << f["threads"] << " threads: time per particle-step from "
                << f["smallest_particles"] << " to " << f["largest_particles"] << " particles varies by a factor "
                << Table::fixed(f["max_over_min"].get<double>(), 2) << "\n";
    std::cout << "results in " << out.root() << ": summary.json, tables/\n";
    return {};
  }

 private:
  static void one_step(sph::Simulation& simulation) {
    simulation.advance_to(simulation.time() + simulation.next_time_step());
  }

  // The copies, each restored from `start`, step `steps` steps at once, one thread each; the
  // throughput is that of all of them together, timed to the last copy's end.
  static void measure_copies(std::vector<sph::Simulation>& copies, const sph::SimulationState& start,
                             std::uint64_t steps, Measurement& m) {
    for (sph::Simulation& copy : copies) copy.restore(start);
    const int n = static_cast<int>(copies.size());
    std::vector<double> seconds(n, 0.0);
    std::vector<std::uint64_t> pairs(n, 0);
#pragma omp parallel num_threads(n)
    {
      const int t = omp_get_thread_num();
      sph::Simulation& copy = copies[t];
      const std::uint64_t pairs0 = copy.pair_interactions();
#pragma omp barrier
      const auto clock_start = std::chrono::steady_clock::now();
      for (std::uint64_t k = 0; k < steps; ++k) one_step(copy);
      seconds[t] = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
      pairs[t] = copy.pair_interactions() - pairs0;
    }
    std::uint64_t all_pairs = 0;
    for (std::uint64_t q : pairs) all_pairs += q;
    m.add_repeat(steps, all_pairs, *std::max_element(seconds.begin(), seconds.end()), n);
  }

  // The speedup of each case on more threads over the same case on the fewest: the median over the
  // repeats of the ratio of the two measurements of the repeat, which stepped the same steps back
  // to back. The machine's speed drifts over minutes (docs/verification/cost-and-performance.md:
  // the two cores at times unequal, for minutes); a ratio of pairs taken seconds apart is what that drift
  // leaves alone, where the ratio of the two medians mixes the repeats' states.
  static double speedup(const Measurement& base, const Measurement& m) {
    std::vector<double> ratios;
    for (std::size_t r = 0; r < m.particle_steps_per_s.size(); ++r)
      ratios.push_back(m.particle_steps_per_s[r] / base.particle_steps_per_s[r]);
    return Measurement::median(ratios);
  }
  static const Measurement* baseline(const std::vector<Measurement>& all, const Measurement& m) {
    const Measurement* best = nullptr;
    for (const Measurement& o : all)
      if (o.scene == m.scene && o.particles == m.particles && o.copies == 0 &&
          (o.threads == 1 || o.equal_split == m.equal_split) && (!best || o.threads < best->threads))
        best = &o;
    return best;
  }

  static nlohmann::json summary_json(const Study& study, const ParameterSet& p, const RunContext& context,
                                     const std::vector<Measurement>& measurements) {
    nlohmann::json j = summary_head(study, p, context);
    j["cores"] = omp_get_num_procs();
    for (const Measurement& m : measurements) {
      const Measurement* base = baseline(measurements, m);
      j["measurements"].push_back({{"scene", m.scene},
                                   {"particles", m.particles},
                                   {"threads", m.threads},
                                   {"independent_copies", m.copies},
                                   {"thread_split", m.threads == 1 || m.copies > 0 ? "none"
                                                    : m.equal_split                 ? "equal"
                                                                                    : "measured"},
                                   {"steps", m.steps},
                                   {"pair_interactions", m.pair_interactions},
                                   {"seconds", m.seconds},
                                   {"particle_steps_per_s", m.particle_steps_per_s},
                                   {"pair_interactions_per_s", m.pair_interactions_per_s},
                                   {"median_particle_steps_per_s", m.median_particle_steps_per_s()},
                                   {"median_pair_interactions_per_s", m.median_pair_interactions_per_s()},
                                   {"ns_per_particle_step", m.ns_per_particle_step()},
                                   {"resident_bytes_per_particle", m.resident_bytes_per_particle},
                                   {"speedup_over_fewest_threads", speedup(*base, m)},
                                   {"ratio_of_medians_over_fewest_threads",
                                    m.median_particle_steps_per_s() / base->median_particle_steps_per_s()}});
    }
    // How flat the time per particle-step is over the sizes of a scene, per thread count.
    struct Spread {
      double slowest = 0.0, fastest = 1e300;
      std::size_t smallest = SIZE_MAX, largest = 0;
    };
    std::map<std::pair<std::string, int>, Spread> spreads;
    for (const Measurement& m : measurements) {
      if (m.copies > 0 || m.equal_split) continue;
      Spread& s = spreads[{m.scene, m.threads}];
      s.slowest = std::max(s.slowest, m.ns_per_particle_step());
      s.fastest = std::min(s.fastest, m.ns_per_particle_step());
      s.smallest = std::min(s.smallest, m.particles);
      s.largest = std::max(s.largest, m.particles);
    }
    j["size_flatness"] = nlohmann::json::array();
    for (const auto& [key, s] : spreads)
      if (s.largest > s.smallest)
        j["size_flatness"].push_back({{"scene", key.first}, {"threads", key.second}, {"smallest_particles", s.smallest},
                                      {"largest_particles", s.largest}, {"max_over_min", s.slowest / s.fastest}});
    j["speedup"] = "speedup_over_fewest_threads: the median over the repeats of the ratio of the repeat's two "
                 "measurements (the same steps, back to back); ratio_of_medians_over_fewest_threads: the ratio of the "
                 "medians; independent_copies > 0: that many copies of the case at once, one thread each, the same "
                 "steps (their speedup is what the cores give for work that shares nothing); thread_split: how the particle "
                 "loops were split over the threads, measured (ranges sized by the threads' speeds, the solver's "
                 "default) or equal (schedule(static))";
    j["units"] = {{"seconds", "s of wall time"},
                  {"pair_interactions", "ordered pairs within the support, momentum pass, per simulation"},
                  {"particle_steps_per_s", "1/s"},
                  {"pair_interactions_per_s", "1/s (ordered pairs within the support, momentum pass)"},
                  {"ns_per_particle_step", "ns"},
                  {"resident_bytes_per_particle",
                   "B: the growth of the resident memory (VmRSS) while the case's simulation was made and took its first "
                   "steps, per particle (what studies/harness/memory.h's estimate that refuses scenes is checked against)"}};
    return j;
  }

  static Table throughput_table(const std::vector<Measurement>& measurements) {
    Table t({"scene", "particles", "threads", "steps", "particle-steps/s", "pair interactions/s", "ns/particle-step",
             "speedup", "B/particle"});
    for (const Measurement& m : measurements) {
      const Measurement* base = baseline(measurements, m);
      const std::string threads =
          std::to_string(m.threads) + (m.copies > 0 ? " copies" : m.equal_split ? " equal split" : "");
      t.add_row({m.scene, std::to_string(m.particles), threads, std::to_string(m.steps),
                 Table::scientific(m.median_particle_steps_per_s()), Table::scientific(m.median_pair_interactions_per_s()),
                 Table::fixed(m.ns_per_particle_step(), 1),
                 Table::fixed(speedup(*base, m), 2), Table::fixed(m.resident_bytes_per_particle, 0)});
    }
    return t;
  }
};

}  // namespace

std::unique_ptr<Study> make_bench_study() { return std::make_unique<BenchStudy>(); }

}  // namespace studies
