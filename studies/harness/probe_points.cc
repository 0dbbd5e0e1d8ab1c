#include "studies/harness/probe_points.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "studies/harness/input_error.h"

namespace studies {

namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

bool parse_number(const std::string& text, double& value) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  return *end == '\0' && std::isfinite(value);
}

}  // namespace

std::vector<std::array<double, 2>> read_probe_points(const std::string& path,
                                                     const reference_fem::ChannelShape& channel) {
  std::ifstream in(path);
  if (!in) throw InputError("probe_points = '" + path + "': cannot open the file (it must exist and be readable)");
  return read_probe_points(in, path, channel);
}

std::vector<std::array<double, 2>> read_probe_points(std::istream& in, const std::string& path,
                                                     const reference_fem::ChannelShape& channel) {
  std::string line;
  if (!std::getline(in, line) || trim(line) != "x,y")
    throw InputError("probe_points = '" + path + "': the first line must be the header 'x,y', got '" + trim(line) +
                     "'");
  std::vector<std::array<double, 2>> points;
  std::ostringstream outside;
  int outside_count = 0;
  for (int number = 2; std::getline(in, line); ++number) {
    if (trim(line).empty()) continue;
    const auto comma = line.find(',');
    double x = 0.0, y = 0.0;
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos ||
        !parse_number(line.substr(0, comma), x) || !parse_number(line.substr(comma + 1), y))
      throw InputError("probe_points = '" + path + "', line " + std::to_string(number) + ": '" + trim(line) +
                       "' is not two finite numbers 'x,y' (SI metres)");
    if (!channel.contains(x, y)) {
      if (outside_count < 20)
        outside << "\n  line " << number << ": (" << x << ", " << y << ") m; the fluid there is " << channel.lower_wall(x)
                << " <= y <= " << channel.upper_wall(x) << " m, 0 <= x <= " << channel.period << " m";
      ++outside_count;
    }
    points.push_back({{x, y}});
  }
  if (outside_count > 0)
    throw InputError("probe_points = '" + path + "': " + std::to_string(outside_count) +
                     " point(s) outside the channel's fluid:" + outside.str());
  if (points.empty()) throw InputError("probe_points = '" + path + "': the file holds no points after its header");
  return points;
}

std::string probe_csv(const std::vector<reference_fem::PointValue>& values) {
  std::ostringstream out;
  out << "x,y,u,v,p\n";
  char buffer[160];
  for (const auto& v : values) {
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%.17g\n", v.x, v.y, v.u, v.v, v.p);
    out << buffer;
  }
  return out.str();
}

}  // namespace studies
