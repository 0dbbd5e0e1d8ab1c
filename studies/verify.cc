// Study `verify` (issue 5): every study's quick variant, one after the other, each into its own
// folder, and one report of them all: report.md and a self-contained report.html (the tables, the
// plots embedded, and for each study what it was compared with). The main job of README's Quick
// start. A study that goes unstable or whose solver fails is reported as such and the others
// still run; verify then exits with code 3 after writing the report.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "input_error.h"
#include "output_directory.h"
#include "plots.h"
#include "reference_fem/channel_flow.h"
#include "sph/simulation.h"
#include "study.h"

namespace studies {

namespace {

namespace fs = std::filesystem;

struct StudyOutcome {
  std::string name, summary, status = "completed", folder;
  double wall_time = 0.0;
  bool completed = true;
};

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

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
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

// A Markdown pipe table (studies::Table::markdown) as an HTML table.
std::string markdown_table_to_html(const std::string& markdown) {
  std::istringstream lines(markdown);
  std::string line, html = "<table>\n";
  int row = 0;
  while (std::getline(lines, line)) {
    if (line.size() < 2 || line[0] != '|') continue;
    if (line.find("---") != std::string::npos) continue;  // the alignment row
    std::vector<std::string> cells;
    std::stringstream parts(line.substr(1));
    std::string cell;
    while (std::getline(parts, cell, '|')) {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    html += "<tr>";
    for (const std::string& c : cells) html += (row == 0 ? "<th>" : "<td>") + escape_html(c) + (row == 0 ? "</th>" : "</td>");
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
    return "every study's quick variant, one after the other, and one report of them all (report.md, report.html)";
  }

  void declare_parameters(ParameterSet& p, bool) const override {
    std::string all;
    for (const auto& study : all_studies())
      if (study->name() != name() && study->name() != "bench") all += (all.empty() ? "" : ",") + study->name();
    p.declare_text("studies", all,
                   "the studies whose quick variants run, comma-separated, in this order (bench measures throughput, "
                   "not accuracy: add it to time the machine)");
  }

  void validate(const ParameterSet& p) const override {
    for (const Study* study : chosen(p)) {
      ParameterSet sp;
      study->declare_parameters(sp, true);
      try {
        study->validate(sp);
      } catch (const InputError& e) {
        throw InputError("study '" + study->name() + "' (quick): " + e.what());
      }
    }
  }

  void run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    std::vector<StudyOutcome> outcomes;
    const auto begin = std::chrono::steady_clock::now();
    for (const Study* study : chosen(p)) {
      StudyOutcome o;
      o.name = study->name();
      o.summary = study->summary();
      o.folder = (fs::path(out.root()) / o.name).string();
      std::cout << "\n=== verify: " << o.name << " (quick) ===\n";
      ParameterSet sp;
      study->declare_parameters(sp, true);
      RunContext c = context;
      c.quick = true;
      c.output_directory = o.folder;
      const auto start = std::chrono::steady_clock::now();
      try {
        study->run(sp, c);
        make_plots(*study, o.folder);
      } catch (const sph::InstabilityError& e) {
        o.completed = false, o.status = std::string("unstable: ") + e.what();
      } catch (const reference_fem::SolverFailure& e) {
        o.completed = false, o.status = std::string("the solver failed: ") + e.what();
      }
      o.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      outcomes.push_back(o);
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    write_reports(out, outcomes, total);
    std::size_t failed = 0;
    std::cout << "\nverify: " << outcomes.size() << " studies in " << total << " s\n";
    for (const StudyOutcome& o : outcomes) {
      std::cout << "  " << o.name << ": " << o.status << " (" << o.wall_time << " s)\n";
      failed += !o.completed;
    }
    std::cout << "report: " << out.file("report.html") << " (and report.md)\n";
    if (failed > 0)
      throw sph::InstabilityError("verify: " + std::to_string(failed) + " of " + std::to_string(outcomes.size()) +
                                  " studies did not complete (report.md says which and why)");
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

  static void write_reports(const OutputDirectory& out, const std::vector<StudyOutcome>& outcomes, double total) {
    std::ostringstream md, html;
    md << "# rbc-sph-verification: verify\n\nEvery study's quick variant (coarser, shorter than the full studies: "
          "their numbers are checks, the full studies' are the results). "
       << outcomes.size() << " studies in " << seconds(total) << " s.\n\n| study | status | wall time [s] |\n| --- | --- | --- |\n";
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rbc-sph-verification: verify</title>\n"
            "<style>body{font-family:sans-serif;max-width:72em;margin:auto;padding:1em}table{border-collapse:"
            "collapse;margin:0.5em 0;font-size:0.85em}td,th{border:1px solid #bbb;padding:0.15em 0.5em;text-align:"
            "right}th{background:#eee}img{max-width:100%}.failed{color:#b00}.ref{color:#333;font-size:0.9em}"
            "</style></head><body>\n<h1>rbc-sph-verification: verify</h1>\n<p>Every study's quick variant (coarser, "
            "shorter than the full studies: their numbers are checks, the full studies' are the results). "
         << outcomes.size() << " studies in " << seconds(total) << " s.</p>\n<table><tr><th>study</th><th>status</th>"
         << "<th>wall time [s]</th></tr>\n";
    for (const StudyOutcome& o : outcomes) {
      md << "| " << o.name << " | " << o.status << " | " << seconds(o.wall_time) << " |\n";
      html << "<tr><td>" << escape_html(o.name) << "</td><td" << (o.completed ? "" : " class=\"failed\"") << ">"
           << escape_html(o.status) << "</td><td>" << seconds(o.wall_time) << "</td></tr>\n";
    }
    html << "</table>\n";
    for (const StudyOutcome& o : outcomes) {
      const fs::path folder(o.folder);
      md << "\n## " << o.name << "\n\n" << o.summary << ". Status: " << o.status << "; results in `" << o.name
         << "/`.\n\n";
      html << "<h2>" << escape_html(o.name) << "</h2>\n<p>" << escape_html(o.summary) << ". Status: "
           << escape_html(o.status) << "; results in <code>" << escape_html(o.name) << "/</code>.</p>\n";
      const std::vector<std::string> references = compared_with(folder / "summary.json");
      if (!references.empty()) {
        md << "Compared with:\n\n";
        html << "<p class=\"ref\">Compared with:</p><ul class=\"ref\">\n";
        for (const std::string& r : references) {
          md << "- " << r << "\n";
          html << "<li>" << escape_html(r) << "</li>\n";
        }
        md << "\n";
        html << "</ul>\n";
      }
      for (const fs::path& table : files_in(folder / "tables", ".md")) {
        const std::string text = read_file(table);
        md << "**" << table.stem().string() << "**\n\n" << text << "\n";
        html << "<h3>" << escape_html(table.stem().string()) << "</h3>\n" << markdown_table_to_html(text);
      }
      for (const fs::path& plot : files_in(folder / "plots", ".png")) {
        const std::string caption = o.name + ": " + plot.stem().string() +
                                    (references.empty() ? std::string() : " (compared with the reference above)");
        md << "![" << caption << "](" << o.name << "/plots/" << plot.filename().string() << ")\n\n";
        html << "<figure><img alt=\"" << escape_html(caption) << "\" src=\"data:image/png;base64,"
             << base64(read_file(plot)) << "\"><figcaption>" << escape_html(caption) << "</figcaption></figure>\n";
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
