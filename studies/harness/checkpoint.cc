#include "studies/harness/checkpoint.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"

namespace fs = std::filesystem;

namespace studies {

double RunRecord::number(const std::string& name) const {
  const auto it = numbers.find(name);
  if (it == numbers.end()) throw std::runtime_error("checkpoint: the run's record has no number '" + name + "'");
  return it->second;
}

const std::vector<double>& RunRecord::array(const std::string& name) const {
  const auto it = arrays.find(name);
  if (it == arrays.end()) throw std::runtime_error("checkpoint: the run's record has no array '" + name + "'");
  return it->second;
}

namespace {

constexpr const char* format_name = "rbc-study checkpoint 3";

// The particle arrays by name: one list for writing and reading.
using RealArray = std::vector<double> sph::Particles::*;
const std::vector<std::pair<const char*, RealArray>>& particle_arrays() {
  static const std::vector<std::pair<const char*, RealArray>> arrays = {
      {"x", &sph::Particles::x},           {"y", &sph::Particles::y},
      {"vx", &sph::Particles::vx},         {"vy", &sph::Particles::vy},
      {"ax", &sph::Particles::ax},         {"ay", &sph::Particles::ay},
      {"rho", &sph::Particles::rho},       {"drho", &sph::Particles::drho},
      {"p", &sph::Particles::p},           {"m", &sph::Particles::m},
      {"mu", &sph::Particles::mu},         {"rho0", &sph::Particles::rho0},
      {"xsph_vx", &sph::Particles::xsph_vx}, {"xsph_vy", &sph::Particles::xsph_vy},
      {"wall_nx", &sph::Particles::wall_nx}, {"wall_ny", &sph::Particles::wall_ny},
      {"wall_depth", &sph::Particles::wall_depth}, {"ghost_vx", &sph::Particles::ghost_vx},
      {"ghost_vy", &sph::Particles::ghost_vy}, {"strain_xx", &sph::Particles::strain_xx},
      {"strain_xy", &sph::Particles::strain_xy}, {"strain_yy", &sph::Particles::strain_yy},
      {"prior_ax", &sph::Particles::prior_ax}, {"prior_ay", &sph::Particles::prior_ay},
      {"shift_x", &sph::Particles::shift_x},   {"shift_y", &sph::Particles::shift_y},
      {"shift_vx", &sph::Particles::shift_vx}, {"shift_vy", &sph::Particles::shift_vy},
      {"correction_xx", &sph::Particles::correction_xx}, {"correction_xy", &sph::Particles::correction_xy},
      {"correction_yy", &sph::Particles::correction_yy}};
  return arrays;
}

template <class T>
std::vector<long> as_long(const std::vector<T>& values) {
  std::vector<long> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = static_cast<long>(values[i]);
  return out;
}

// Counters are below 2^53 and so exact as doubles.
double as_real(std::uint64_t n) { return static_cast<double>(n); }
std::uint64_t as_count(double x) { return static_cast<std::uint64_t>(x); }

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  Hdf5File h5(path);
  const sph::SimulationState& s = c.state;
  h5.attribute("/", "format", format_name);
  h5.attribute("/", "finished", c.finished ? 1.0 : 0.0);
  for (const auto& [name, member] : particle_arrays()) h5.write("state/particles", name, s.particles.*member);
  h5.write("state/particles", "kind", as_long(s.particles.kind));
  h5.write("state/particles", "id", as_long(s.particles.id));
  h5.write("state/particles", "ring", as_long(s.particles.ring));
  h5.attribute("state", "time", s.time);
  h5.attribute("state", "time_error", s.time_error);
  h5.attribute("state", "rates_time", s.rates_time);
  h5.attribute("state", "max_acceleration", s.max_acceleration);
  h5.attribute("state", "membrane_stiffness", s.membrane_stiffness);
  h5.attribute("state", "advection_interval", s.advection_interval);
  h5.attribute("state", "advection_elapsed", s.advection_elapsed);
  h5.attribute("state", "advection_steps", as_real(s.advection_steps));
  h5.attribute("state", "steps", as_real(s.steps));
  h5.attribute("state", "pair_interactions", as_real(s.pair_interactions));
  h5.attribute("state", "neighbour_builds", as_real(s.neighbour_builds));
  h5.write("state", "built_x", s.built_x);
  h5.write("state", "built_y", s.built_y);
  const sph::ViscousOperator& op = s.viscous_operator;
  h5.write("state/viscous_operator", "weight", op.weight);
  h5.write("state/viscous_operator", "wall_diagonal", op.wall_diagonal);
  h5.write("state/viscous_operator", "wall_source_x", op.wall_source_x);
  h5.write("state/viscous_operator", "wall_source_y", op.wall_source_y);
  const sph::ImplicitViscosity::State& iv = s.implicit_viscosity;
  h5.attribute("state/implicit_viscosity", "warm", iv.warm ? 1.0 : 0.0);
  h5.attribute("state/implicit_viscosity", "half_steps", as_real(iv.half_steps));
  h5.attribute("state/implicit_viscosity", "solves", as_real(iv.solves));
  h5.attribute("state/implicit_viscosity", "iterations", as_real(iv.iterations));
  h5.write("state/implicit_viscosity", "increment_x", iv.increment_x);
  h5.write("state/implicit_viscosity", "increment_y", iv.increment_y);
  h5.attribute("record", "format", format_name);  // the group exists even for an empty record
  for (const auto& [name, values] : c.record.arrays) h5.write("record", name, values);
  for (const auto& [name, value] : c.record.numbers) h5.attribute("record", name, value);
  h5.close();
}

Checkpoint read_checkpoint(const std::string& path) {
  Hdf5Reader h5(path);
  if (h5.text_attribute("/", "format") != format_name)
    throw std::runtime_error("'" + path + "' is not an rbc-study checkpoint (" + format_name + ")");
  Checkpoint c;
  c.finished = h5.real_attribute("/", "finished") != 0.0;
  sph::SimulationState& s = c.state;
  for (const auto& [name, member] : particle_arrays()) s.particles.*member = h5.reals(std::string("state/particles/") + name);
  for (long k : h5.integers("state/particles/kind")) s.particles.kind.push_back(static_cast<sph::Kind>(k));
  for (long k : h5.integers("state/particles/id")) s.particles.id.push_back(k);
  for (long k : h5.integers("state/particles/ring")) s.particles.ring.push_back(static_cast<std::int32_t>(k));
  s.time = h5.real_attribute("state", "time");
  s.time_error = h5.real_attribute("state", "time_error");
  s.rates_time = h5.real_attribute("state", "rates_time");
  s.max_acceleration = h5.real_attribute("state", "max_acceleration");
  s.membrane_stiffness = h5.real_attribute("state", "membrane_stiffness");
  s.advection_interval = h5.real_attribute("state", "advection_interval");
  s.advection_elapsed = h5.real_attribute("state", "advection_elapsed");
  s.advection_steps = as_count(h5.real_attribute("state", "advection_steps"));
  s.steps = as_count(h5.real_attribute("state", "steps"));
  s.pair_interactions = as_count(h5.real_attribute("state", "pair_interactions"));
  s.neighbour_builds = as_count(h5.real_attribute("state", "neighbour_builds"));
  s.built_x = h5.reals("state/built_x");
  s.built_y = h5.reals("state/built_y");
  sph::ViscousOperator& op = s.viscous_operator;
  op.weight = h5.reals("state/viscous_operator/weight");
  op.wall_diagonal = h5.reals("state/viscous_operator/wall_diagonal");
  op.wall_source_x = h5.reals("state/viscous_operator/wall_source_x");
  op.wall_source_y = h5.reals("state/viscous_operator/wall_source_y");
  sph::ImplicitViscosity::State& iv = s.implicit_viscosity;
  iv.warm = h5.real_attribute("state/implicit_viscosity", "warm") != 0.0;
  iv.half_steps = as_count(h5.real_attribute("state/implicit_viscosity", "half_steps"));
  iv.solves = as_count(h5.real_attribute("state/implicit_viscosity", "solves"));
  iv.iterations = as_count(h5.real_attribute("state/implicit_viscosity", "iterations"));
  iv.increment_x = h5.reals("state/implicit_viscosity/increment_x");
  iv.increment_y = h5.reals("state/implicit_viscosity/increment_y");
  for (const std::string& name : h5.datasets("record")) c.record.arrays[name] = h5.reals("record/" + name);
  for (const std::string& name : h5.attributes("record"))
    if (name != "format") c.record.numbers[name] = h5.real_attribute("record", name);
  return c;
}

// The stop flag: set by the handler, read by the runs after every step.
namespace {
volatile std::sig_atomic_t requested_stop = 0;
extern "C" void request_stop(int signal) {
  requested_stop = signal;
  std::signal(signal, SIG_DFL);  // a second signal ends the process at once
}
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

int stop_signal() { return requested_stop; }

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
const char* signal_name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }
}  // namespace

Checkpoints::Checkpoints(const OutputDirectory& out, const CheckpointSettings& settings)
    : out_(out), settings_(settings), last_write_(now()) {}

std::string Checkpoints::path(const std::string& tag) const { return out_.file("checkpoints/" + tag + ".h5"); }

Checkpoints::Restored Checkpoints::restore(const std::string& tag, sph::Simulation& simulation,
                                           RunRecord& record) const {
  if (!settings_.restart || !fs::exists(path(tag))) return Restored::nothing;
  Checkpoint c = read_checkpoint(path(tag));
  try {
    simulation.restore(c.state);
  } catch (const std::invalid_argument& e) {
    throw InputError("--restart: checkpoint '" + path(tag) + "' does not fit run " + tag + ": " + e.what());
  }
  record = std::move(c.record);
  return c.finished ? Restored::finished : Restored::unfinished;
}

void Checkpoints::write(const std::string& tag, const sph::Simulation& simulation, const RunRecord& record,
                        bool finished) {
  write_checkpoint(path(tag), {simulation.state(), record, finished});
  last_write_ = now();
}

void Checkpoints::after_step(const std::string& tag, const sph::Simulation& simulation,
                             const std::function<RunRecord()>& record) {
  const int signal = stop_signal();
  if (signal == 0 && !(settings_.interval > 0.0 && now() - last_write_ >= settings_.interval)) return;
  write(tag, simulation, record(), false);
  if (signal != 0) {
    std::ostringstream message;
    message << "stopped by " << signal_name(signal) << " at t = " << simulation.time() << " s (step "
            << simulation.steps() << ") of run " << tag << "; its checkpoint is " << path(tag);
    throw Interrupted(signal, message.str());
  }
}

void Checkpoints::finish(const std::string& tag, const sph::Simulation& simulation, const RunRecord& record) {
  write(tag, simulation, record, true);
}

void Checkpoints::remove_all() const {
  std::error_code error;
  fs::remove_all(fs::path(out_.root()) / "checkpoints", error);
}

void begin_checkpointed_run(const OutputDirectory& out, const CheckpointedCommand& command) {
  std::error_code error;
  fs::remove_all(fs::path(out.root()) / "checkpoints", error);  // another run's checkpoints
  nlohmann::json j;
  j["study"] = command.study;
  j["quick"] = command.quick;
  j["parameters"] = command.parameters;
  out.write_text("checkpoints/command.json", j.dump(2) + "\n");
}

CheckpointedCommand read_checkpointed_command(const std::string& directory) {
  const fs::path file = fs::path(directory) / "checkpoints" / "command.json";
  std::ifstream in(file);
  if (!in)
    throw InputError("--restart '" + directory + "': no checkpointed run there (" + file.string() +
                     " is missing); allowed: the output folder of a stopped run of a study that can restart");
  CheckpointedCommand c;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    c.study = j.at("study").get<std::string>();
    c.quick = j.at("quick").get<bool>();
    c.parameters = j.at("parameters").get<std::map<std::string, std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--restart '" + directory + "': " + file.string() + " cannot be read: " + e.what());
  }
  return c;
}

void require_same_parameters(const ParameterSet& parameters, const CheckpointedCommand& command,
                             const std::string& directory) {
  for (const auto& p : parameters.all()) {
    // A check's bound judges the results and does not change them: a restart may set it anew.
    if (p.name.rfind("check.", 0) == 0) continue;
    const auto it = command.parameters.find(p.name);
    if (it == command.parameters.end() || it->second != p.value)
      throw InputError("--restart '" + directory + "': parameter '" + p.name + "' = '" + p.value +
                       "' differs from the stopped run's '" +
                       (it == command.parameters.end() ? std::string("(none)") : it->second) +
                       "'; a restart continues the same run (leave out --set/--prm, or start afresh)");
  }
}

}  // namespace studies
