// Study `verify`: every study's quick variant, one after the other, each into its own folder,
// and one verdict of them all: every check of every study (studies/harness/check.h), the failures first,
// in report.md, a self-contained report.html (the verdict, then each study's tables, plots and
// what it was compared with) and junit.xml (one test case per check, the format CI systems show).
// The main job of README's Quick start. Every study runs whatever fails before it; a study that
// goes unstable or whose solver fails is reported as such, and verify then exits with code 3
// after writing the report; otherwise with code 4 if any check failed. The bounds of the studies'
// checks are its parameters too: STUDY.check.NAME.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/plots.h"
#include "reference_fem/channel_flow.h"
#include "sph/simulation.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

namespace fs = std::filesystem;

struct StudyOutcome {
  std::string name, summary, status = "completed", folder;
  double wall_time = 0.0;
  bool completed = true, plots_failed = false;
  std::vector<Check> checks;
};

std::string escape_xml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else if (c == '\'') out += "&apos;";
    else out += c;
  }
  return out;
}

// The status of a study in the report: whether it completed, and its checks.
std::string status_of(const StudyOutcome& o) {
  if (!o.completed) return o.status;
  const std::size_t failed = failures(o.checks);
  const std::string n = std::to_string(o.checks.size()) + (o.checks.size() == 1 ? " check" : " checks");
  return (failed == 0 ? "PASS (" + n + ")" : "FAIL (" + std::to_string(failed) + " of " + n + ")") +
         (o.plots_failed ? "; its plot script failed" : "");
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string seconds(double s) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(1);
  text << s;
  return text.str();
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {table[v >> 18 & 63], table[v >> 12 & 63], table[v >> 6 & 63], table[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {table[v >> 18 & 63], table[v >> 12 & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {table[v >> 18 & 63], table[v >> 12 & 63], table[v >> 6 & 63], '='};
  }
  return out;
}

// A Markdown pipe table (studies::Table::markdown) as an HTML table; a row with a cell equal to
// `marked` is marked failed.
std::string markdown_table_to_html(const std::string& markdown, const std::string& marked = "") {
  std::istringstream lines(markdown);
  std::string line, html = "<table>\n";
  int row = 0;
  while (std::getline(lines, line)) {
    if (line.size() < 2 || line[0] != '|') continue;
    if (line.find("---") != std::string::npos) continue;  // the alignment row
    const std::vector<std::string> cells = Table::markdown_cells(line);
    const bool mark = row > 0 && !marked.empty() && std::find(cells.begin(), cells.end(), marked) != cells.end();
    html += mark ? "<tr class=\"failed\">" : "<tr>";
    for (const std::string& c : cells) html += (row == 0 ? "<th>" : "<td>") + escape_xml(c) + (row == 0 ? "</th>" : "</td>");
    html += "</tr>\n";
    ++row;
  }
  return html + "</table>\n";
}

// What a study's summary.json says it was compared with: its reference(s) and error definition.
std::vector<std::string> compared_with(const fs::path& summary_path) {
  std::vector<std::string> lines;
  std::ifstream in(summary_path);
  if (!in) return lines;
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return lines;
  }
  auto add = [&](const std::string& label, const nlohmann::json& value) {
    if (value.is_string()) lines.push_back(label + ": " + value.get<std::string>());
    else if (value.is_object())
      for (const auto& [key, item] : value.items()) {
        if (item.is_string()) lines.push_back(label + " (" + key + "): " + item.get<std::string>());
        else if (item.is_object() && item.contains("reference") && item["reference"].is_string())
          lines.push_back(label + " (" + key + "): " + item["reference"].get<std::string>());
        else if (item.is_object() && item.contains("problem") && item["problem"].is_string())
          lines.push_back(label + " (" + key + "): " + item["problem"].get<std::string>());
      }
  };
  for (const char* key : {"reference", "references"})
    if (s.contains(key)) add("reference", s[key]);
  if (s.contains("error_definition")) add("errors", s["error_definition"]);
  return lines;
}

std::vector<fs::path> files_in(const fs::path& folder, const std::string& extension) {
  std::vector<fs::path> files;
  if (fs::is_directory(folder))
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

class VerifyStudy : public Study {
 public:
  std::string name() const override { return "verify"; }
  std::string summary() const override {
    return "every study's quick variant, one after the other, and the verdict of all their checks (report.md, "
           "report.html, junit.xml)";
  }

  void declare_parameters(ParameterSet& p, bool) const override {
    std::string all;
    for (const auto& study : all_studies())
      if (study->name() != name() && study->name() != "bench") all += (all.empty() ? "" : ",") + study->name();
    p.declare_text("studies", all,
                   "the studies whose quick variants run, comma-separated, in this order (bench measures throughput, "
                   "not accuracy: add it to time the machine)");
    // Every study's check bounds (their quick defaults), as STUDY.check.NAME.
    for (const auto& study : all_studies()) {
      if (study->name() == name()) continue;
      for (const auto& parameter : check_parameters(*study)) {
        const std::string prefixed = study->name() + "." + parameter.name;
        if (parameter.type == ParameterSet::Type::interval)
          p.declare_interval(prefixed, parameter.default_value, parameter.unit, parameter.meaning);
        else
          p.declare_real_unbounded(prefixed, parameter.default_value, parameter.unit, parameter.meaning);
      }
    }
  }

  void validate(const ParameterSet& p) const override {
    for (const Study* study : chosen(p)) {
      const ParameterSet sp = quick_parameters(*study, p);
      try {
        study->validate(sp);
      } catch (const InputError& e) {
        throw InputError("study '" + study->name() + "' (quick): " + e.what());
      }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    std::vector<StudyOutcome> outcomes;
    const auto begin = std::chrono::steady_clock::now();
    for (const Study* study : chosen(p)) {
      StudyOutcome o;
      o.name = study->name();
      o.summary = study->summary();
      o.folder = (fs::path(out.root()) / o.name).string();
      std::cout << "\n=== verify: " << o.name << " (quick) ===\n";
      const ParameterSet sp = quick_parameters(*study, p);
      RunContext c = context;
      c.quick = true;
      c.output_directory = o.folder;
      c.command = quick_command(*study, p);
      c.started = std::chrono::steady_clock::now();
      const auto start = std::chrono::steady_clock::now();
      try {
        o.checks = study->run(sp, c);
        o.plots_failed = make_plots(*study, o.folder) == Plots::failed;
        print_verdict(std::cout, o.checks);
      } catch (const sph::InstabilityError& e) {
        o.completed = false, o.status = std::string("unstable: ") + e.what();
      } catch (const reference_fem::SolverFailure& e) {
        o.completed = false, o.status = std::string("the solver failed: ") + e.what();
      }
      o.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      outcomes.push_back(o);
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::vector<Check> checks;
    for (const StudyOutcome& o : outcomes) checks.insert(checks.end(), o.checks.begin(), o.checks.end());
    write_reports(out, outcomes, checks, total);
    write_junit(out, outcomes, total);
    write_checks(out, checks);
    nlohmann::json summary = summary_head(*this, p, context);
    summary.update({{"wall_time_s", total}, {"checks", checks_json(checks)}});
    for (const StudyOutcome& o : outcomes)
      summary["studies"].push_back({{"study", o.name},
                                    {"completed", o.completed},
                                    {"status", status_of(o)},
                                    {"checks", o.checks.size()},
                                    {"failed_checks", failures(o.checks)},
                                    {"wall_time_s", o.wall_time}});
    out.write_text("summary.json", summary.dump(2) + "\n");
    std::size_t incomplete = 0, plots_failed = 0;
    std::cout << "\nverify: " << outcomes.size() << " studies in " << seconds(total) << " s\n";
    for (const StudyOutcome& o : outcomes) {
      std::cout << "  " << o.name << ": " << status_of(o) << " (" << seconds(o.wall_time) << " s)\n";
      incomplete += !o.completed;
      plots_failed += o.plots_failed;
    }
    std::cout << "report: " << out.file("report.html") << " (and report.md, junit.xml)\n";
    if (incomplete > 0)
      throw sph::InstabilityError("verify: " + std::to_string(incomplete) + " of " + std::to_string(outcomes.size()) +
                                  " studies did not complete (report.md says which and why)");
    if (plots_failed > 0 && failures(checks) == 0)
      throw PlotsFailed("verify: the plot scripts of " + std::to_string(plots_failed) + " of " +
                        std::to_string(outcomes.size()) + " studies failed (report.md says which); every check passed");
    return checks;
  }

 private:
  std::vector<const Study*> chosen(const ParameterSet& p) const {
    std::vector<const Study*> list;
    for (const std::string& n : p.text_list("studies")) {
      if (n == name()) throw InputError("parameter 'studies' = '" + p.text("studies") + "': verify cannot run itself");
      const Study& study = find_study(n);  // InputError naming the known studies
      if (std::find(list.begin(), list.end(), &study) != list.end())
        throw InputError("parameter 'studies' = '" + p.text("studies") + "': '" + n + "' is repeated");
      list.push_back(&study);
    }
    return list;
  }

  // A study's parameters for its quick variant, with the check bounds verify was given for it.
  static ParameterSet quick_parameters(const Study& study, const ParameterSet& p) {
    ParameterSet sp;
    study.declare_parameters(sp, true);
    for (const auto& parameter : check_parameters(study)) {
      const std::string prefixed = study.name() + "." + parameter.name;
      if (p.given(prefixed)) sp.set(parameter.name, p.text(prefixed));
    }
    return sp;
  }

  // The command that runs what verify runs of a study: its quick variant with the bounds given.
  static std::string quick_command(const Study& study, const ParameterSet& p) {
    std::string command = "rbc-study run " + study.name() + " --quick";
    for (const auto& parameter : check_parameters(study)) {
      const std::string prefixed = study.name() + "." + parameter.name;
      if (p.given(prefixed)) command += " --set " + parameter.name + "=" + p.text(prefixed);
    }
    return command;
  }

  // The check bounds of a study's quick variant.
  static std::vector<ParameterSet::Parameter> check_parameters(const Study& study) {
    ParameterSet sp;
    study.declare_parameters(sp, true);
    std::vector<ParameterSet::Parameter> list;
    for (const auto& parameter : sp.all())
      if (parameter.name.rfind("check.", 0) == 0) list.push_back(parameter);
    return list;
  }

  // One test case per check, and one per study that did not complete; the suite per study.
  static void write_junit(const OutputDirectory& out, const std::vector<StudyOutcome>& outcomes, double total) {
    std::size_t tests = 0, failed = 0, errors = 0;
    for (const StudyOutcome& o : outcomes) {
      tests += o.checks.size() + (o.completed ? 0 : 1);
      failed += failures(o.checks);
      errors += !o.completed;
    }
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"verify\" tests=\"" << tests
        << "\" failures=\"" << failed << "\" errors=\"" << errors << "\" time=\"" << seconds(total) << "\">\n";
    for (const StudyOutcome& o : outcomes) {
      xml << "  <testsuite name=\"" << escape_xml(o.name) << "\" tests=\""
          << o.checks.size() + (o.completed ? 0 : 1) << "\" failures=\"" << failures(o.checks) << "\" errors=\""
          << (o.completed ? 0 : 1) << "\" time=\"" << seconds(o.wall_time) << "\">\n";
      if (!o.completed)
        xml << "    <testcase classname=\"" << escape_xml(o.name) << "\" name=\"run\"><error message=\""
            << escape_xml(o.status) << "\"/></testcase>\n";
      for (const Check& c : o.checks) {
        xml << "    <testcase classname=\"" << escape_xml(o.name) << "\" name=\""
            << escape_xml(c.name + (c.where.empty() ? "" : " [" + c.where + "]")) << "\"";
        if (c.passed()) {
          xml << "/>\n";
        } else {
          xml << "><failure message=\"" << escape_xml(c.statement()) << "\">" << escape_xml(c.reference + "; " + c.reason)
              << "</failure></testcase>\n";
        }
      }
      xml << "  </testsuite>\n";
    }
    xml << "</testsuites>\n";
    out.write_text("junit.xml", xml.str());
  }

  static void write_reports(const OutputDirectory& out, const std::vector<StudyOutcome>& outcomes,
                            const std::vector<Check>& checks, double total) {
    const std::size_t failed = failures(checks);
    std::size_t incomplete = 0;
    for (const StudyOutcome& o : outcomes) incomplete += !o.completed;
    const bool passed = failed == 0 && incomplete == 0;
    std::ostringstream verdict_line;
    verdict_line << (passed ? "PASS" : "FAIL") << ": " << checks.size() - failed << " of " << checks.size()
                 << " checks passed";
    if (failed > 0) verdict_line << ", " << failed << " failed";
    if (incomplete > 0) verdict_line << ", " << incomplete << " of " << outcomes.size() << " studies did not complete";
    const Table verdict = checks_table(checks);
    std::ostringstream md, html;
    md << "# rbc-sph-verification: verify\n\n**Verdict: " << verdict_line.str() << ".**\n\n"
       << outcomes.size() << " studies, each in its quick variant (coarser, shorter than the full studies), in "
       << seconds(total) << " s. Every check, the failures first:\n\n"
       << verdict.markdown() << "\n| study | status | wall time [s] |\n| --- | --- | --- |\n";
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rbc-sph-verification: verify</title>\n"
            "<style>body{font-family:sans-serif;max-width:72em;margin:auto;padding:1em}table{border-collapse:"
            "collapse;margin:0.5em 0;font-size:0.85em}td,th{border:1px solid #bbb;padding:0.15em 0.5em;text-align:"
            "right}th{background:#eee}img{max-width:100%}.failed{color:#b00;font-weight:bold}.verdict{font-size:1.3em;font-weight:bold}.passed{color:#070}.ref{color:#333;font-size:0.9em}"
            "</style></head><body>\n<h1>rbc-sph-verification: verify</h1>\n<p>Every study's quick variant (coarser, "
            "shorter than the full studies: their numbers are checks, the full studies' are the results). "
         << outcomes.size() << " studies in " << seconds(total) << " s.</p>\n"
         << "<p class=\"verdict " << (passed ? "passed" : "failed") << "\">Verdict: " << escape_xml(verdict_line.str())
         << ".</p>\n" << markdown_table_to_html(verdict.markdown(), "FAIL")
         << "<table><tr><th>study</th><th>status</th><th>wall time [s]</th></tr>\n";
    for (const StudyOutcome& o : outcomes) {
      const bool ok = o.completed && failures(o.checks) == 0;
      md << "| " << o.name << " | " << status_of(o) << " | " << seconds(o.wall_time) << " |\n";
      html << "<tr><td>" << escape_xml(o.name) << "</td><td" << (ok ? "" : " class=\"failed\"") << ">"
           << escape_xml(status_of(o)) << "</td><td>" << seconds(o.wall_time) << "</td></tr>\n";
    }
    html << "</table>\n";
    for (const StudyOutcome& o : outcomes) {
      const fs::path folder(o.folder);
      md << "\n## " << o.name << "\n\n" << o.summary << ". Status: " << status_of(o) << "; results in `" << o.name
         << "/`.\n\n";
      html << "<h2>" << escape_xml(o.name) << "</h2>\n<p>" << escape_xml(o.summary) << ". Status: "
           << escape_xml(status_of(o)) << "; results in <code>" << escape_xml(o.name) << "/</code>.</p>\n";
      const std::vector<std::string> references = compared_with(folder / "summary.json");
      if (!references.empty()) {
        md << "Compared with:\n\n";
        html << "<p class=\"ref\">Compared with:</p><ul class=\"ref\">\n";
        for (const std::string& r : references) {
          md << "- " << r << "\n";
          html << "<li>" << escape_xml(r) << "</li>\n";
        }
        md << "\n";
        html << "</ul>\n";
      }
      for (const fs::path& table : files_in(folder / "tables", ".md")) {
        const std::string text = read_file(table);
        md << "**" << table.stem().string() << "**\n\n" << text << "\n";
        html << "<h3>" << escape_xml(table.stem().string()) << "</h3>\n" << markdown_table_to_html(text);
      }
      for (const fs::path& plot : files_in(folder / "plots", ".png")) {
        const std::string caption = o.name + ": " + plot.stem().string() +
                                    (references.empty() ? std::string() : " (compared with the reference above)");
        md << "![" << caption << "](" << o.name << "/plots/" << plot.filename().string() << ")\n\n";
        html << "<figure><img alt=\"" << escape_xml(caption) << "\" src=\"data:image/png;base64,"
             << base64(read_file(plot)) << "\"><figcaption>" << escape_xml(caption) << "</figcaption></figure>\n";
      }
    }
    html << "</body></html>\n";
    out.write_text("report.md", md.str());
    out.write_text("report.html", html.str());
  }
};

}  // namespace

std::unique_ptr<Study> make_verify_study() { return std::make_unique<VerifyStudy>(); }

}  // namespace studies
