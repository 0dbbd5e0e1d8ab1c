// The checks of a study: a measured value against a stated bound, with the reference it is
// compared with and the reason for the bound (docs/verification/README.md, how to read a verdict). Each
// bound is a parameter `check.NAME`, listed by `rbc-study params` with its default and reason and
// set with --set like any other; a study declares its checks once (CheckDefinition), adds the
// values it measured (Verdict::add), and returns the verdict. A run whose verdict has a failed
// check exits with code 4 after every result is written.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/harness/parameters.h"

namespace studies {

class Hdf5File;
class OutputDirectory;
class Table;

enum class BoundKind { at_most, at_least, within };

// One description of a check: its parameter's name and defaults, what it measures, what the value
// is compared with and why the bound is what it is. A bound `within` is written "lower,upper".
struct CheckDefinition {
  std::string name;      // the parameter is check.NAME
  std::string quantity;  // what is measured
  std::string unit;      // of the quantity and its bound ("" for a ratio)
  BoundKind kind = BoundKind::at_most;
  std::string full_bound, quick_bound;  // defaults of the full study and of its quick variant
  std::string reference;                // what the value is compared with, and its source
  std::string reason;                   // why the bound: an error estimate, a physical limit, a figure
};

struct Bound {
  BoundKind kind = BoundKind::at_most;
  double lower = 0.0, upper = 0.0;  // at_most: upper; at_least: lower; within: both, inclusive
  bool holds(double value) const;   // a value that is not a number holds no bound
  std::string text() const;         // "<= 0.003", ">= 1.5", "in [1, 1.5]"
};

struct Check {
  std::string study, name, where, quantity, unit, reference, reason;
  double value = 0.0;
  Bound bound;
  bool passed() const { return bound.holds(value); }
  // "poiseuille-convergence: L2 [n = 40, t = 0.225 s] = 0.0041, bound <= 0.003"
  std::string statement() const;
};

// Declares check.NAME with the full or the quick default.
void declare_check(ParameterSet& parameters, const CheckDefinition& definition, bool quick);
// The bound check.NAME holds now.
Bound bound_of(const ParameterSet& parameters, const CheckDefinition& definition);

// The checks of one run of a study.
class Verdict {
 public:
  Verdict(const ParameterSet& parameters, std::string study) : parameters_(parameters), study_(std::move(study)) {}
  // Adds the measured value against check.NAME's bound times `scale` (a bound stated at one
  // resolution and scaled to another by the scheme's order; the reason says how). `where` tells
  // the instances of one check apart: "n = 40, t = 0.225 s".
  void add(const CheckDefinition& definition, const std::string& where, double value, double scale = 1.0);
  const std::vector<Check>& checks() const { return checks_; }

 private:
  const ParameterSet& parameters_;
  std::string study_;
  std::vector<Check> checks_;
};

std::size_t failures(const std::vector<Check>& checks);
// summary.json's "checks": every check with its value and bound as numbers.
nlohmann::json checks_json(const std::vector<Check>& checks);
// The verdict table, failures first: study, check, where, value, bound, reference, PASS/FAIL.
Table checks_table(const std::vector<Check>& checks);
// tables/checks.{txt,md,tex} and, where the study writes results.h5, /checks/K with the check's
// fields as attributes.
void write_checks(const OutputDirectory& out, const std::vector<Check>& checks);
void write_checks(Hdf5File& h5, const std::vector<Check>& checks);
// The verdict as the end of a run prints it: one study's checks as a table, then "verdict: PASS,
// all N checks" or "verdict: FAIL, K of N checks failed:" and each failure's statement.
void print_verdict(std::ostream& out, const std::vector<Check>& checks);

}  // namespace studies
