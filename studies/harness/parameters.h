// The parameters of a study: each declared once with its default, unit, meaning and allowed
// range, so that `rbc-study params` prints them, a .prm file or --set overrides them, and every
// value is checked where it enters (style.md: parameters are data).
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace studies {

// A value as the messages and tags print it: the stream's shortest default form (1e-06, 0.5).
std::string number(double value);

class ParameterSet {
 public:
  enum class Type { real, integer, real_list, integer_list, choice, flag, text, interval };

  struct Parameter {
    std::string name, default_value, unit, meaning;
    Type type = Type::real;
    double lower = 0.0, upper = 0.0;  // allowed range of each number
    bool lower_inclusive = true;
    bool has_lower = false, has_upper = false;
    std::vector<std::string> choices;
    std::string value;  // as given (or the default)
    bool given = false;
    std::string allowed() const;  // "> 0", "4 <= n <= 100000", "one of a, b", ...
  };

  // Real number > lower (exclusive) or >= lower (inclusive); upper bound optional.
  void declare_real(const std::string& name, const std::string& default_value, const std::string& unit,
                    const std::string& meaning, double lower, bool lower_inclusive,
                    double upper = 0.0, bool has_upper = false);
  void declare_real_unbounded(const std::string& name, const std::string& default_value,
                              const std::string& unit, const std::string& meaning);
  void declare_integer(const std::string& name, const std::string& default_value,
                       const std::string& meaning, long lower, long upper);
  // Comma-separated lists; every element in range, strictly increasing.
  void declare_real_list(const std::string& name, const std::string& default_value,
                         const std::string& unit, const std::string& meaning, double lower,
                         bool lower_inclusive);
  void declare_integer_list(const std::string& name, const std::string& default_value,
                            const std::string& meaning, long lower, long upper);
  void declare_choice(const std::string& name, const std::string& default_value,
                      const std::string& meaning, const std::vector<std::string>& choices);
  void declare_flag(const std::string& name, bool default_value, const std::string& meaning);
  // Two numbers "lower,upper" with lower <= upper, any sign (a range a value must lie in).
  void declare_interval(const std::string& name, const std::string& default_value, const std::string& unit,
                        const std::string& meaning);
  // Free text that must not be empty (a file name); what it means is checked by the study.
  void declare_text(const std::string& name, const std::string& default_value, const std::string& meaning);
  // Changes the default of a declared parameter (a study's quick variant).
  void set_default(const std::string& name, const std::string& value);
  // One more value of a declared choice, with what it means appended to the parameter's meaning:
  // a scene's own value beside the generic ones (the start-up scenes' equation_of_state = auto).
  void add_choice(const std::string& name, const std::string& choice, const std::string& meaning);

  // Throws InputError naming the parameter, the value and what is allowed; an unknown name lists
  // the known ones.
  void set(const std::string& name, const std::string& value);
  // "name=value".
  void set_assignment(const std::string& assignment);
  // A deal.II-style parameter file: lines "set name = value", '#' comments. The stream form
  // names `source` in its messages (what the fuzz target feeds, tests/fuzz).
  void read_prm(const std::string& path);
  void read_prm(std::istream& in, const std::string& source);

  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  std::vector<double> real_list(const std::string& name) const;
  std::vector<long> integer_list(const std::string& name) const;
  std::string choice(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::string text(const std::string& name) const;
  std::pair<double, double> interval(const std::string& name) const;
  // A text parameter as a comma-separated list, each item trimmed (a trailing comma gives an
  // empty last item).
  std::vector<std::string> text_list(const std::string& name) const;

  // Whether the parameter was set (by --set, a .prm file or set()) rather than left at its default.
  bool given(const std::string& name) const;
  const std::vector<Parameter>& all() const { return parameters_; }
  void print_table(std::ostream&) const;
  void print_prm(std::ostream&) const;

 private:
  Parameter& find(const std::string& name);
  const Parameter& find(const std::string& name) const;
  void declare(Parameter p);
  void check_value(const Parameter& p, const std::string& value) const;

  std::vector<Parameter> parameters_;
};

}  // namespace studies
