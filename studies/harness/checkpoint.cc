#include "studies/harness/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"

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

constexpr const char* format_name = "rbc-study checkpoint 4";

// The header at the start of every checkpoint, in HDF5's user block (the library and h5py read
// the file past it): text lines "key value", then zeros to header_bytes.
//   rbc-study checkpoint 4
//   code v1.2-3-gabcdef      the rbc-study that wrote it
//   study poiseuille-convergence
//   run poiseuille_n020
//   bytes 123456             the whole file's length
//   crc64 0123456789abcdef   CRC-64 (ECMA-182, as xz) of the bytes after the header
constexpr std::size_t header_bytes = 512;

// CRC-64/XZ (ECMA-182 polynomial, reflected), bytewise from its table.
std::uint64_t crc64(std::uint64_t crc, const unsigned char* data, std::size_t size) {
  static const std::array<std::uint64_t, 256> table = [] {
    std::array<std::uint64_t, 256> t{};
    for (std::uint64_t k = 0; k < 256; ++k) {
      std::uint64_t c = k;
      for (int bit = 0; bit < 8; ++bit) c = (c & 1) ? (c >> 1) ^ 0xC96C5795D7870F42ULL : c >> 1;
      t[k] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t k = 0; k < size; ++k) crc = table[(crc ^ data[k]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

Checkpoint read_checkpoint_contents(const std::string& path);

struct Header {
  std::map<std::string, std::string> fields;
  std::string field(const std::string& key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
  }
};

// The length and the CRC-64 of what follows the header in an open file.
std::pair<std::uint64_t, std::uint64_t> body_length_and_crc(int fd) {
  std::vector<unsigned char> buffer(1 << 20);
  std::uint64_t crc = 0, length = header_bytes;
  off_t offset = header_bytes;
  for (;;) {
    const ssize_t n = ::pread(fd, buffer.data(), buffer.size(), offset);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::system_error(errno, std::generic_category(), "read");
    if (n == 0) break;
    crc = crc64(crc, buffer.data(), static_cast<std::size_t>(n));
    offset += n;
    length += static_cast<std::uint64_t>(n);
  }
  return {length, crc};
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// The file: the header, in the user block the HDF5 image was made with (the library's image
// leaves it out), then the image.
std::string sealed(const std::string& image, const Checkpoint& c) {
  const std::uint64_t crc = crc64(0, reinterpret_cast<const unsigned char*>(image.data()), image.size());
  std::string header = std::string(format_name) + "\ncode " + code_version() + "\nstudy " + c.study + "\nrun " +
                       c.run + "\nbytes " + std::to_string(header_bytes + image.size()) + "\ncrc64 " + hex(crc) +
                       "\n";
  if (header.size() >= header_bytes) throw std::logic_error("checkpoint: the header does not fit its block");
  header.resize(header_bytes, '\0');
  return header + image;
}

// Reads and verifies the header of `path`; throws CheckpointRefused saying what is wrong.
Header verified_header(const std::string& path, const std::string& study) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw CheckpointRefused("checkpoint '" + path + "' cannot be opened: " + std::strerror(errno));
  std::string text(header_bytes, '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  std::pair<std::uint64_t, std::uint64_t> body{0, 0};
  std::string read_error;
  try {
    if (n == static_cast<ssize_t>(header_bytes)) body = body_length_and_crc(fd);
  } catch (const std::system_error& e) {
    read_error = e.code().message();
  }
  ::close(fd);
  const std::string name = "checkpoint '" + path + "'";
  if (!read_error.empty()) throw CheckpointRefused(name + " cannot be read: " + read_error);
  const std::size_t got = n > 0 ? static_cast<std::size_t>(n) : 0;
  if (got >= 8 && text.compare(0, 8, "\x89HDF\r\n\x1a\n") == 0)
    throw CheckpointRefused(name + " has no checkpoint header: it was written by an rbc-study older than the "
                            "format '" + format_name + "', or is not a checkpoint");
  if (got < 21 || text.compare(0, 21, "rbc-study checkpoint ") != 0)
    throw CheckpointRefused(name + " is not an rbc-study checkpoint");
  if (got < header_bytes)
    throw CheckpointRefused(name + " is cut short: " + std::to_string(got) + " bytes, less than its header");
  Header header;
  std::istringstream lines(text.substr(0, text.find('\0')));
  std::string line;
  std::getline(lines, line);
  if (line != format_name)
    throw CheckpointRefused(name + " is of the format '" + line + "', and this rbc-study reads '" + format_name +
                            "' only");
  while (std::getline(lines, line)) {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos) header.fields[line.substr(0, space)] = line.substr(space + 1);
  }
  if (!study.empty() && header.field("study") != study)
    throw CheckpointRefused(name + " is of study '" + header.field("study") + "', not '" + study + "'");
  const std::string length = std::to_string(body.first);
  if (header.field("bytes") != length)
    throw CheckpointRefused(name + " is cut short: " + length + " bytes of the " + header.field("bytes") +
                            " written (a crash of the machine, or a copy that did not finish)");
  if (header.field("crc64") != hex(body.second))
    throw CheckpointRefused(name + " is damaged: the CRC-64 of its contents is " + hex(body.second) +
                            ", not the " + header.field("crc64") + " written");
  return header;
}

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

std::string previous_checkpoint(const std::string& path) {
  const std::string suffix = ".h5";
  const bool h5 = path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (h5 ? path.substr(0, path.size() - suffix.size()) : path) + ".previous.h5";
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  Hdf5File h5(path, header_bytes);
  const sph::SimulationState& s = c.state;
  h5.attribute("/", "format", format_name);
  h5.attribute("/", "finished", c.finished ? 1.0 : 0.0);
  for (const auto& [name, member] : particle_arrays()) h5.write("state/particles", name, s.particles.*member);
  h5.write("state/particles", "kind", as_long(s.particles.kind));
  h5.write("state/particles", "id", as_long(s.particles.id));
  h5.write("state/particles", "ring", as_long(s.particles.ring));
  h5.write("state/particles", "cell", as_long(s.particles.cell));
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
  OutputDirectory::write_temporary(path, sealed(h5.image(), c), true);
  // The two generations: once the new file is whole on the disk, the newest becomes the previous
  // one and the new file the newest.
  std::error_code error;
  if (fs::exists(path, error)) {
    fs::rename(path, previous_checkpoint(path), error);
    if (error) {
      std::error_code ignored;
      fs::remove(OutputDirectory::temporary(path), ignored);
      throw std::system_error(error, "cannot rename '" + path + "' to '" + previous_checkpoint(path) + "'");
    }
  }
  OutputDirectory::publish(path);
  sync_to_disk(fs::path(path).parent_path().string());
}

Checkpoint read_checkpoint(const std::string& path, const std::string& study) {
  const Header header = verified_header(path, study);
  try {
    Checkpoint c = read_checkpoint_contents(path);
    c.study = header.field("study");
    c.run = header.field("run");
    c.code_version = header.field("code");
    return c;
  } catch (const std::runtime_error& e) {
    throw CheckpointRefused("checkpoint '" + path + "' cannot be read: " + e.what());
  }
}

namespace {
Checkpoint read_checkpoint_contents(const std::string& path) {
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
  if (h5.exists("state/particles/cell")) {
    for (long k : h5.integers("state/particles/cell")) s.particles.cell.push_back(static_cast<std::int32_t>(k));
  } else {  // a checkpoint without the cell array holds one cell at most: cell 0
    for (sph::Kind k : s.particles.kind)
      s.particles.cell.push_back(k == sph::Kind::membrane || k == sph::Kind::cytoplasm ? 0 : -1);
  }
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
}  // namespace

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
  const std::string newest = path(tag), previous = previous_checkpoint(newest);
  if (!settings_.restart || (!fs::exists(newest) && !fs::exists(previous))) return Restored::nothing;
  // The newest generation, or the one before it when the newest is refused.
  Checkpoint c;
  std::string used, refused;
  for (const std::string& file : {newest, previous}) {
    if (!fs::exists(file)) continue;
    try {
      c = read_checkpoint(file, settings_.study);
      used = file;
      break;
    } catch (const CheckpointRefused& e) {
      refused += std::string(refused.empty() ? "" : "; ") + e.what();
    }
  }
  if (used.empty())
    throw InputError("--restart: run " + tag + " has no checkpoint to continue from: " + refused +
                     ". To run " + tag + " afresh within the restart, remove " + newest + " and " + previous +
                     "; or start the study afresh without --restart");
  if (used == previous)
    std::cerr << "rbc-study: " << (refused.empty() ? "checkpoint '" + newest + "' is missing" : refused)
              << "; run " << tag << " continues from its previous checkpoint '" << previous << "' (t = "
              << c.state.time << " s)\n";
  if (c.code_version != code_version())
    std::cerr << "rbc-study: checkpoint '" << used << "' was written by rbc-study " << c.code_version
              << ", this is " << code_version() << ": the run continues bit for bit only if the two compute alike\n";
  try {
    simulation.restore(c.state);
  } catch (const std::invalid_argument& e) {
    throw InputError("--restart: checkpoint '" + used + "' does not fit run " + tag + ": " + e.what());
  }
  record = std::move(c.record);
  return c.finished ? Restored::finished : Restored::unfinished;
}

void Checkpoints::write(const std::string& tag, const sph::Simulation& simulation, const RunRecord& record,
                        bool finished) {
  write_checkpoint(path(tag), {simulation.state(), record, finished, settings_.study, tag, code_version()});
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

namespace {

void write_checkpointed_command(const OutputDirectory& out, const CheckpointedCommand& command) {
  nlohmann::json j;
  j["study"] = command.study;
  j["quick"] = command.quick;
  j["parameters"] = command.parameters;
  j["stopped_wall_times_s"] = command.stopped_wall_times;
  out.write_text("checkpoints/command.json", j.dump(2) + "\n", true);
}

}  // namespace

void begin_checkpointed_run(const OutputDirectory& out, const CheckpointedCommand& command) {
  std::error_code error;
  fs::remove_all(fs::path(out.root()) / "checkpoints", error);  // another run's checkpoints
  write_checkpointed_command(out, command);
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
    c.stopped_wall_times = j.value("stopped_wall_times_s", std::vector<double>{});
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--restart '" + directory + "': " + file.string() + " cannot be read: " + e.what());
  }
  return c;
}

void record_stopped_invocation(const std::string& directory, double wall_time) {
  CheckpointedCommand command = read_checkpointed_command(directory);
  command.stopped_wall_times.push_back(wall_time);
  write_checkpointed_command(OutputDirectory(directory), command);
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
