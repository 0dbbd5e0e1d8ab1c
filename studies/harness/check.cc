#include "studies/harness/check.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <tuple>

#include "studies/harness/hdf5_file.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

std::string parameter_name(const CheckDefinition& d) { return "check." + d.name; }

const char* kind_name(BoundKind kind) {
  switch (kind) {
    case BoundKind::at_most: return "at_most";
    case BoundKind::at_least: return "at_least";
    case BoundKind::within: return "within";
  }
  return "";
}

std::string value_text(double value) {
  std::ostringstream s;
  s.precision(4);
  s << value;
  return s.str();
}

}  // namespace

bool Bound::holds(double value) const {
  if (!std::isfinite(value)) return false;
  switch (kind) {
    case BoundKind::at_most: return value <= upper;
    case BoundKind::at_least: return value >= lower;
    case BoundKind::within: return value >= lower && value <= upper;
  }
  return false;
}

std::string Bound::text() const {
  switch (kind) {
    case BoundKind::at_most: return "<= " + value_text(upper);
    case BoundKind::at_least: return ">= " + value_text(lower);
    case BoundKind::within: return "in [" + value_text(lower) + ", " + value_text(upper) + "]";
  }
  return "";
}

namespace {
std::string with_unit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}
}  // namespace

std::string Check::statement() const {
  return study + ": " + name + (where.empty() ? "" : " [" + where + "]") + " = " + with_unit(value_text(value), unit) +
         ", bound " + with_unit(bound.text(), unit) + " (" + quantity + ")";
}

void declare_check(ParameterSet& p, const CheckDefinition& d, bool quick) {
  const std::string& value = quick ? d.quick_bound : d.full_bound;
  const std::string relation = d.kind == BoundKind::at_most    ? "upper bound"
                               : d.kind == BoundKind::at_least ? "lower bound"
                                                               : "range (lower,upper)";
  const std::string meaning = relation + " of the check on " + d.quantity + ", against " + d.reference +
                              "; why: " + d.reason;
  if (d.kind == BoundKind::within) p.declare_interval(parameter_name(d), value, d.unit, meaning);
  else p.declare_real_unbounded(parameter_name(d), value, d.unit, meaning);
}

Bound bound_of(const ParameterSet& p, const CheckDefinition& d) {
  Bound b;
  b.kind = d.kind;
  if (d.kind == BoundKind::within) std::tie(b.lower, b.upper) = p.interval(parameter_name(d));
  else b.lower = b.upper = p.real(parameter_name(d));
  return b;
}

void Verdict::add(const CheckDefinition& d, const std::string& where, double value, double scale) {
  Check c;
  c.study = study_;
  c.name = d.name;
  c.where = where;
  c.quantity = d.quantity;
  c.unit = d.unit;
  c.reference = d.reference;
  c.reason = d.reason;
  c.value = value;
  c.bound = bound_of(parameters_, d);
  c.bound.lower *= scale;
  c.bound.upper *= scale;
  checks_.push_back(std::move(c));
}

std::size_t failures(const std::vector<Check>& checks) {
  std::size_t n = 0;
  for (const Check& c : checks) n += !c.passed();
  return n;
}

nlohmann::json checks_json(const std::vector<Check>& checks) {
  nlohmann::json list = nlohmann::json::array();
  for (const Check& c : checks) {
    nlohmann::json j = {{"study", c.study},          {"name", c.name},
                        {"where", c.where},          {"quantity", c.quantity},
                        {"unit", c.unit},            {"bound_kind", kind_name(c.bound.kind)},
                        {"bound", c.bound.text()},   {"reference", c.reference},
                        {"reason", c.reason},        {"passed", c.passed()}};
    // JSON has no NaN: a value that is not a number (a quantity that could not be measured) is null.
    j["value"] = std::isfinite(c.value) ? nlohmann::json(c.value) : nlohmann::json(nullptr);
    if (c.bound.kind != BoundKind::at_most) j["lower"] = c.bound.lower;
    if (c.bound.kind != BoundKind::at_least) j["upper"] = c.bound.upper;
    list.push_back(j);
  }
  return list;
}

namespace {
// The checks in the order every verdict table lists them: the failures first, each group in the
// order the checks were made.
std::vector<const Check*> failures_first(const std::vector<Check>& checks) {
  std::vector<const Check*> ordered;
  for (bool failed : {true, false})
    for (const Check& c : checks)
      if (c.passed() != failed) ordered.push_back(&c);
  return ordered;
}
}  // namespace

Table checks_table(const std::vector<Check>& checks) {
  Table t({"study", "check", "where", "value", "bound", "reference", "verdict"});
  for (const Check* c : failures_first(checks))
    t.add_row({c->study, c->name, c->where, with_unit(value_text(c->value), c->unit),
               with_unit(c->bound.text(), c->unit), c->reference, c->passed() ? "PASS" : "FAIL"});
  return t;
}

void write_checks(const OutputDirectory& out, const std::vector<Check>& checks) {
  out.write_table("checks", checks_table(checks), "the checks of the run, failures first");
}

void write_checks(Hdf5File& h5, const std::vector<Check>& checks) {
  for (std::size_t k = 0; k < checks.size(); ++k) {
    const Check& c = checks[k];
    const std::string group = "checks/" + std::to_string(k);
    h5.attribute(group, "study", c.study);
    h5.attribute(group, "name", c.name);
    h5.attribute(group, "where", c.where);
    h5.attribute(group, "quantity", c.quantity);
    h5.attribute(group, "unit", c.unit);
    h5.attribute(group, "value", c.value);
    h5.attribute(group, "bound_kind", kind_name(c.bound.kind));
    h5.attribute(group, "lower", c.bound.kind == BoundKind::at_most ? -INFINITY : c.bound.lower);
    h5.attribute(group, "upper", c.bound.kind == BoundKind::at_least ? INFINITY : c.bound.upper);
    h5.attribute(group, "reference", c.reference);
    h5.attribute(group, "reason", c.reason);
    h5.attribute(group, "passed", c.passed() ? 1.0 : 0.0);
  }
}

void print_verdict(std::ostream& out, const std::vector<Check>& checks) {
  if (checks.empty()) return;
  const bool one_study = std::all_of(checks.begin(), checks.end(),
                                     [&](const Check& c) { return c.study == checks.front().study; });
  // One study's checks as a table for the terminal: what was checked where, the value against its
  // bound (the references and reasons are in tables/checks.* and summary.json). Several studies'
  // (verify's) are in its report; the terminal gets the failures.
  if (one_study) {
    Table t({"check", "where", "value", "bound", "verdict"});
    for (const Check* c : failures_first(checks))
      t.add_row({c->name, c->where, with_unit(value_text(c->value), c->unit), with_unit(c->bound.text(), c->unit),
                 c->passed() ? "PASS" : "FAIL"});
    out << "\n" << checks.front().study << ": the checks\n" << t.text();
  }
  const std::size_t failed = failures(checks);
  if (failed == 0) {
    out << "verdict: PASS, " << (checks.size() == 1 ? "the one check" : "all " + std::to_string(checks.size()) + " checks")
        << "\n";
    return;
  }
  out << "verdict: FAIL, " << failed << " of " << checks.size() << " checks failed:\n";
  for (const Check& c : checks)
    if (!c.passed()) out << "  " << c.statement() << "\n";
}

}  // namespace studies
