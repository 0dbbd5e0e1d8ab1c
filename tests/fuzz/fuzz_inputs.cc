// The fuzz target of the input readers (libFuzzer, clang from Debian): the
// parameter reader (a .prm file or --set assignments, then the SPH numerics every SPH study reads
// from them) and the probe-file reader (against a straight channel and the contraction). Whatever
// the bytes, a reader either takes them or throws InputError naming what is wrong; any other
// exception, a crash, a leak or undefined behaviour is a finding (built with AddressSanitizer
// and UndefinedBehaviorSanitizer). The first byte chooses the reader.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "reference_fem/channel_shape.h"
#include "studies/harness/input_error.h"
#include "studies/harness/parameters.h"
#include "studies/harness/probe_points.h"
#include "studies/scenes/sph_numerics.h"

namespace {

// The SPH numerics of every SPH study, and one parameter of each other kind.
studies::ParameterSet declared_parameters() {
  studies::ParameterSet p;
  studies::declare_sph_numerics_parameters(p, "2.5e-4", "sound speed");
  studies::declare_viscous_integration_parameters(p);
  p.declare_real("body_force", "2e-4", "m/s^2", "body force", 0.0, false);
  p.declare_real_unbounded("offset", "0", "m", "an unbounded real");
  p.declare_integer("repeats", "1", "repeats", 1, 100);
  p.declare_real_list("times", "0.0225,0.225", "s", "comparison times", 0.0, false);
  p.declare_integer_list("resolutions", "10,20", "particles across", 4, 100000);
  p.declare_flag("snapshots", true, "snapshots");
  p.declare_text("parameter_sets", "thesis", "names");
  p.declare_interval("check.range", "1,1.5", "", "a check's range");
  return p;
}

void read_parameters(const std::string& text, bool as_assignments) {
  studies::ParameterSet p = declared_parameters();
  std::istringstream in(text);
  if (as_assignments) {
    for (std::string line; std::getline(in, line);) p.set_assignment(line);
  } else {
    p.read_prm(in, "fuzz.prm");
  }
  // Every value read back as its type, as a study reads it.
  for (const auto& parameter : p.all()) {
    switch (parameter.type) {
      case studies::ParameterSet::Type::real: (void)p.real(parameter.name); break;
      case studies::ParameterSet::Type::integer: (void)p.integer(parameter.name); break;
      case studies::ParameterSet::Type::real_list: (void)p.real_list(parameter.name); break;
      case studies::ParameterSet::Type::integer_list: (void)p.integer_list(parameter.name); break;
      case studies::ParameterSet::Type::choice: (void)p.choice(parameter.name); break;
      case studies::ParameterSet::Type::flag: (void)p.flag(parameter.name); break;
      case studies::ParameterSet::Type::text: (void)p.text_list(parameter.name); break;
      case studies::ParameterSet::Type::interval: (void)p.interval(parameter.name); break;
    }
  }
  sph::Physics physics;
  studies::read_sph_numerics(p, 1e-5, physics);
}

void read_probes(const std::string& text, bool contraction) {
  reference_fem::ChannelShape channel;
  channel.period = 50e-6;
  channel.centre_y = 7.5e-6;
  channel.knot_x = contraction ? std::vector<double>{0.0, 20e-6, 22e-6, 28e-6, 30e-6, 50e-6}
                               : std::vector<double>{0.0, 50e-6};
  channel.knot_width = contraction ? std::vector<double>{15e-6, 15e-6, 5e-6, 5e-6, 15e-6, 15e-6}
                                   : std::vector<double>{15e-6, 15e-6};
  std::istringstream in(text);
  (void)studies::read_probe_points(in, "fuzz.csv", channel);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: read_parameters(text, false); break;
      case 1: read_parameters(text, true); break;
      case 2: read_probes(text, false); break;
      default: read_probes(text, true); break;
    }
  } catch (const studies::InputError&) {
    // Refused with a message: what a bad input must get.
  }
  return 0;
}
