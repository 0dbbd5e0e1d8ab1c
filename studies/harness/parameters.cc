#include "studies/harness/parameters.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "studies/harness/input_error.h"

namespace studies {

namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> items;
  std::stringstream stream(s);
  std::string item;
  while (std::getline(stream, item, ',')) items.push_back(trim(item));
  if (!s.empty() && s.back() == ',') items.push_back("");
  return items;
}

bool parse_real(const std::string& text, double& value) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(value);
}

bool parse_integer(const std::string& text, long& value) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtol(s.c_str(), &end, 10);
  return errno == 0 && end == s.c_str() + s.size();
}

ParameterSet::Parameter make(const std::string& name, const std::string& default_value,
                             const std::string& unit, const std::string& meaning) {
  ParameterSet::Parameter p;
  p.name = name;
  p.default_value = default_value;
  p.unit = unit;
  p.meaning = meaning;
  return p;
}

[[noreturn]] void refuse(const ParameterSet::Parameter& p, const std::string& value,
                         const std::string& why) {
  throw InputError("parameter '" + p.name + "' = '" + value + "': " + why + "; allowed: " + p.allowed() +
                   (p.unit.empty() ? "" : " (" + p.unit + ")"));
}

}  // namespace

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string ParameterSet::Parameter::allowed() const {
  std::string range;
  if (has_lower) range = std::string(lower_inclusive ? ">= " : "> ") + number(lower);
  if (has_upper) range += (range.empty() ? "" : " and ") + std::string("<= ") + number(upper);
  switch (type) {
    case Type::real: return "a number" + (range.empty() ? "" : " " + range);
    case Type::integer: return "a whole number" + (range.empty() ? "" : " " + range);
    case Type::real_list:
      return "a comma-separated, increasing list of numbers" + (range.empty() ? "" : ", each " + range);
    case Type::integer_list:
      return "a comma-separated, increasing list of whole numbers" +
             (range.empty() ? "" : ", each " + range);
    case Type::choice: {
      std::string s = "one of ";
      for (std::size_t k = 0; k < choices.size(); ++k) s += (k ? ", " : "") + choices[k];
      return s;
    }
    case Type::flag: return "true or false";
    case Type::text: return "a non-empty text";
    case Type::interval: return "two numbers lower,upper with lower <= upper";
  }
  return "";
}

void ParameterSet::declare(Parameter p) {
  p.value = p.default_value;
  check_value(p, p.value);  // a bad default is a programming error: fail loudly at once
  parameters_.push_back(std::move(p));
}

void ParameterSet::declare_real(const std::string& name, const std::string& default_value,
                                const std::string& unit, const std::string& meaning, double lower,
                                bool lower_inclusive, double upper, bool has_upper) {
  Parameter p = make(name, default_value, unit, meaning);
  p.type = Type::real;
  p.lower = lower;
  p.lower_inclusive = lower_inclusive;
  p.has_lower = true;
  p.upper = upper;
  p.has_upper = has_upper;
  declare(std::move(p));
}

void ParameterSet::declare_real_unbounded(const std::string& name, const std::string& default_value,
                                          const std::string& unit, const std::string& meaning) {
  Parameter p = make(name, default_value, unit, meaning);
  p.type = Type::real;
  declare(std::move(p));
}

void ParameterSet::declare_integer(const std::string& name, const std::string& default_value,
                                   const std::string& meaning, long lower, long upper) {
  Parameter p = make(name, default_value, "", meaning);
  p.type = Type::integer;
  p.lower = double(lower);
  p.upper = double(upper);
  p.has_lower = p.has_upper = true;
  declare(std::move(p));
}

void ParameterSet::declare_real_list(const std::string& name, const std::string& default_value,
                                     const std::string& unit, const std::string& meaning,
                                     double lower, bool lower_inclusive) {
  Parameter p = make(name, default_value, unit, meaning);
  p.type = Type::real_list;
  p.lower = lower;
  p.lower_inclusive = lower_inclusive;
  p.has_lower = true;
  declare(std::move(p));
}

void ParameterSet::declare_integer_list(const std::string& name, const std::string& default_value,
                                        const std::string& meaning, long lower, long upper) {
  Parameter p = make(name, default_value, "", meaning);
  p.type = Type::integer_list;
  p.lower = double(lower);
  p.upper = double(upper);
  p.has_lower = p.has_upper = true;
  declare(std::move(p));
}

void ParameterSet::declare_choice(const std::string& name, const std::string& default_value,
                                  const std::string& meaning, const std::vector<std::string>& choices) {
  Parameter p = make(name, default_value, "", meaning);
  p.type = Type::choice;
  p.choices = choices;
  declare(std::move(p));
}

void ParameterSet::declare_text(const std::string& name, const std::string& default_value,
                                const std::string& meaning) {
  Parameter p = make(name, default_value, "", meaning);
  p.type = Type::text;
  declare(std::move(p));
}

void ParameterSet::declare_interval(const std::string& name, const std::string& default_value,
                                    const std::string& unit, const std::string& meaning) {
  Parameter p = make(name, default_value, unit, meaning);
  p.type = Type::interval;
  declare(std::move(p));
}

void ParameterSet::declare_flag(const std::string& name, bool default_value, const std::string& meaning) {
  Parameter p = make(name, default_value ? "true" : "false", "", meaning);
  p.type = Type::flag;
  declare(std::move(p));
}

void ParameterSet::set_default(const std::string& name, const std::string& value) {
  Parameter& p = find(name);
  check_value(p, value);
  p.default_value = value;
  if (!p.given) p.value = value;
}

void ParameterSet::add_choice(const std::string& name, const std::string& choice, const std::string& meaning) {
  Parameter& p = find(name);
  if (p.type != Type::choice) throw std::logic_error("parameter '" + name + "' is not a choice");
  p.choices.push_back(choice);
  p.meaning += "; " + meaning;
}

void ParameterSet::check_value(const Parameter& p, const std::string& value) const {
  auto in_range = [&](double v) {
    if (p.has_lower && (p.lower_inclusive ? v < p.lower : v <= p.lower)) return false;
    if (p.has_upper && v > p.upper) return false;
    return true;
  };
  switch (p.type) {
    case Type::real: {
      double v;
      if (!parse_real(value, v)) refuse(p, value, "not a number");
      if (!in_range(v)) refuse(p, value, "out of range");
      break;
    }
    case Type::integer: {
      long v;
      if (!parse_integer(value, v)) refuse(p, value, "not a whole number");
      if (!in_range(double(v))) refuse(p, value, "out of range");
      break;
    }
    case Type::real_list:
    case Type::integer_list: {
      const auto items = split_list(value);
      if (items.empty()) refuse(p, value, "empty list");
      double previous = -INFINITY;
      for (const auto& item : items) {
        double v;
        long k;
        if (p.type == Type::real_list ? !parse_real(item, v) : !parse_integer(item, k))
          refuse(p, value, "'" + item + "' is not a " +
                               std::string(p.type == Type::real_list ? "number" : "whole number"));
        if (p.type == Type::integer_list) v = double(k);
        if (!in_range(v)) refuse(p, value, "'" + item + "' is out of range");
        if (!(v > previous)) refuse(p, value, "the list is not strictly increasing");
        previous = v;
      }
      break;
    }
    case Type::choice:
      if (std::find(p.choices.begin(), p.choices.end(), trim(value)) == p.choices.end())
        refuse(p, value, "unknown choice");
      break;
    case Type::flag:
      if (trim(value) != "true" && trim(value) != "false") refuse(p, value, "not a flag");
      break;
    case Type::text:
      if (trim(value).empty()) refuse(p, value, "empty");
      break;
    case Type::interval: {
      const auto items = split_list(value);
      double lower, upper;
      if (items.size() != 2) refuse(p, value, "not two numbers");
      if (!parse_real(items[0], lower) || !parse_real(items[1], upper)) refuse(p, value, "not two numbers");
      if (lower > upper) refuse(p, value, "lower > upper");
      break;
    }
  }
}

ParameterSet::Parameter& ParameterSet::find(const std::string& name) {
  return const_cast<Parameter&>(static_cast<const ParameterSet&>(*this).find(name));
}

const ParameterSet::Parameter& ParameterSet::find(const std::string& name) const {
  for (const auto& p : parameters_)
    if (p.name == name) return p;
  std::string known;
  for (const auto& p : parameters_) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError("unknown parameter '" + name + "'; known parameters: " + known);
}

void ParameterSet::set(const std::string& name, const std::string& value) {
  Parameter& p = find(trim(name));
  check_value(p, value);
  p.value = trim(value);
  p.given = true;
}

void ParameterSet::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw InputError("--set '" + assignment + "': expected name=value");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

void ParameterSet::read_prm(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("parameter file '" + path + "' cannot be read");
  read_prm(in, path);
}

void ParameterSet::read_prm(std::istream& in, const std::string& path) {
  std::string line;
  int number_of_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (line.rfind("set ", 0) != 0 || eq == std::string::npos)
      throw InputError(path + ":" + std::to_string(number_of_line) + ": expected 'set name = value', got '" +
                       line + "'");
    set(line.substr(4, eq - 4), line.substr(eq + 1));
  }
}

double ParameterSet::real(const std::string& name) const {
  double v = 0.0;
  parse_real(find(name).value, v);
  return v;
}

long ParameterSet::integer(const std::string& name) const {
  long v = 0;
  parse_integer(find(name).value, v);
  return v;
}

std::vector<double> ParameterSet::real_list(const std::string& name) const {
  std::vector<double> values;
  for (const auto& item : split_list(find(name).value)) {
    double v = 0.0;
    parse_real(item, v);
    values.push_back(v);
  }
  return values;
}

std::vector<long> ParameterSet::integer_list(const std::string& name) const {
  std::vector<long> values;
  for (const auto& item : split_list(find(name).value)) {
    long v = 0;
    parse_integer(item, v);
    values.push_back(v);
  }
  return values;
}

bool ParameterSet::given(const std::string& name) const { return find(name).given; }

std::string ParameterSet::choice(const std::string& name) const { return trim(find(name).value); }

bool ParameterSet::flag(const std::string& name) const { return trim(find(name).value) == "true"; }

std::string ParameterSet::text(const std::string& name) const { return trim(find(name).value); }

std::pair<double, double> ParameterSet::interval(const std::string& name) const {
  const auto items = split_list(find(name).value);
  double lower = 0.0, upper = 0.0;
  parse_real(items.at(0), lower);
  parse_real(items.at(1), upper);
  return {lower, upper};
}

std::vector<std::string> ParameterSet::text_list(const std::string& name) const { return split_list(text(name)); }

void ParameterSet::print_table(std::ostream& out) const {
  for (const auto& p : parameters_) {
    out << p.name << " = " << p.default_value << (p.unit.empty() ? "" : " " + p.unit) << "\n"
        << "    " << p.meaning << "\n"
        << "    allowed: " << p.allowed() << "\n";
  }
}

void ParameterSet::print_prm(std::ostream& out) const {
  for (const auto& p : parameters_) {
    out << "# " << p.meaning << (p.unit.empty() ? "" : " [" + p.unit + "]") << "; allowed: " << p.allowed()
        << "\n"
        << "set " << p.name << " = " << p.value << "\n\n";
  }
}

}  // namespace studies
