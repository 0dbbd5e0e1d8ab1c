#include "studies/harness/memory.h"

#include <malloc.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "studies/harness/input_error.h"

namespace studies {

namespace {
// The value of `key` (in kB) in a /proc file of "Key:   value kB" lines; -1 if absent.
double proc_kilobytes(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, key.size() + 1, key + ":") == 0) return std::stod(line.substr(key.size() + 1));
  return -1.0;
}

// A cgroup v2 file of one number ("max" when unlimited); -1 if absent or unlimited.
double cgroup_bytes(const std::string& name) {
  std::ifstream in("/sys/fs/cgroup/" + name);
  std::string value;
  if (!(in >> value) || value == "max") return -1.0;
  return std::stod(value);
}

std::string gibibytes(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}
}  // namespace

void release_free_memory() { malloc_trim(0); }

std::size_t resident_bytes() {
  const double kilobytes = proc_kilobytes("/proc/self/status", "VmRSS");
  return kilobytes > 0.0 ? static_cast<std::size_t>(kilobytes * 1024.0) : 0;
}

double available_memory_bytes() {
  double available = proc_kilobytes("/proc/meminfo", "MemAvailable") * 1024.0;
  const double limit = cgroup_bytes("memory.max"), used = cgroup_bytes("memory.current");
  if (limit > 0.0 && used >= 0.0) available = available > 0.0 ? std::min(available, limit - used) : limit - used;
  return std::max(0.0, available);
}

double simulation_bytes(double particles, double bytes_per_particle) {
  return fixed_simulation_bytes + particles * bytes_per_particle;
}

void require_memory_for(double particles, double bytes_per_particle, const std::string& what) {
  const double needed = simulation_bytes(particles, bytes_per_particle), available = available_memory_bytes();
  if (available <= 0.0 || needed <= available) return;
  std::ostringstream message;
  message.precision(3);
  message << what << " would have about " << particles << " particles, "
          << "which need about " << gibibytes(needed) << " (" << static_cast<long>(bytes_per_particle)
          << " bytes per particle), and the machine has " << gibibytes(available)
          << " available; allowed: a scene of at most about "
          << std::max(0.0, available - fixed_simulation_bytes) / bytes_per_particle << " particles";
  throw InputError(message.str());
}

}  // namespace studies
