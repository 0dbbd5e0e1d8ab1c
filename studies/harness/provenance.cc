#include "studies/harness/provenance.h"

#include <omp.h>
#include <sys/utsname.h>

#include <fstream>
#include <thread>

#include "rbc_code_version.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/study.h"

namespace studies {

std::string code_version() { return RBC_CODE_VERSION; }

std::string machine_description() {
  std::string cpu = "unknown processor";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  utsname system{};
  const std::string os = uname(&system) == 0 ? std::string(system.sysname) + " " + system.release : "";
  const unsigned cores = std::thread::hardware_concurrency();
  return std::to_string(cores) + (cores == 1 ? " core, " : " cores, ") + cpu + (os.empty() ? "" : ", " + os);
}

nlohmann::json parameters_json(const ParameterSet& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& parameter : p.all()) {
    const std::string& n = parameter.name;
    switch (parameter.type) {
      case ParameterSet::Type::real: j[n] = p.real(n); break;
      case ParameterSet::Type::integer: j[n] = p.integer(n); break;
      case ParameterSet::Type::real_list: j[n] = p.real_list(n); break;
      case ParameterSet::Type::integer_list: j[n] = p.integer_list(n); break;
      case ParameterSet::Type::flag: j[n] = p.flag(n); break;
      case ParameterSet::Type::interval: {
        const auto [lower, upper] = p.interval(n);
        j[n] = {lower, upper};
        break;
      }
      case ParameterSet::Type::choice:
      case ParameterSet::Type::text: j[n] = p.text(n); break;
    }
  }
  return j;
}

nlohmann::json summary_head(const Study& study, const ParameterSet& p, const RunContext& context) {
  // A restarted study's wall time is that of every invocation that ran it, each listed.
  std::vector<double> invocations = context.earlier_wall_times;
  invocations.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - context.started).count());
  double wall_time = 0.0;
  for (double t : invocations) wall_time += t;
  return {{"study", study.name()},
          {"quick", context.quick},
          {"threads", omp_get_max_threads()},
          {"ranks", context.ranks},
          {"parameters", parameters_json(p)},
          {"provenance",
           {{"command", context.command},
            {"code_version", code_version()},
            {"machine", machine_description()},
            {"wall_time_s", wall_time},
            {"invocation_wall_times_s", invocations}}}};
}

Hdf5File results_file(const OutputDirectory& out, const Study& study, const ParameterSet& p, const RunContext& context) {
  Hdf5File h5(out.file("results.h5"));
  const nlohmann::json head = summary_head(study, p, context);
  h5.attribute("/", "study", head["study"].get<std::string>());
  h5.integer_attribute("/", "quick", head["quick"].get<bool>() ? 1 : 0);
  h5.integer_attribute("/", "threads", head["threads"].get<long>());
  h5.integer_attribute("/", "ranks", head["ranks"].get<long>());
  h5.attribute("/", "parameters", head["parameters"].dump());
  for (const char* key : {"command", "code_version", "machine"})
    h5.attribute("/", key, head["provenance"][key].get<std::string>());
  return h5;
}

}  // namespace studies
