// The repository speaks of itself alone: no file of it (code, comments, strings, parameter files,
// scripts, plots, tests, docs) names a development ticket or the work that made it; every document a file
// cites is in the repository, and every section of docs/physics.md a comment cites exists; the
// README is the user's entry, not a notebook.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path source = RBC_SOURCE_DIR;

// Every text file of the source tree: not the git directory, build or results folders.
std::vector<fs::path> source_files() {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(source); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0 || name.rfind("results", 0) == 0 ||
                               name == "__pycache__")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string extension = it->path().extension().string();
    if (extension == ".png" || extension == ".pdf" || extension == ".h5") continue;
    files.push_back(it->path());
  }
  return files;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Each line of `text` matching `pattern`, as "FILE:LINE: text".
std::vector<std::string> matching_lines(const fs::path& file, const std::regex& pattern) {
  std::vector<std::string> found;
  std::istringstream lines(contents(file));
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number)
    if (std::regex_search(line, pattern))
      found.push_back(fs::relative(file, source).string() + ":" + std::to_string(number) + ": " + line);
  return found;
}

TEST(RepositoryText, NamesNoDevelopmentTicket) {
  const std::regex process(R"(\bissues?\s*#?\d+|\bsessions?\b|\bitem \d+|Issue\d+[A-Za-z]*)", std::regex::icase);
  std::vector<std::string> found;
  for (const fs::path& file : source_files())
    for (const std::string& line : matching_lines(file, process)) found.push_back(line);
  EXPECT_TRUE(found.empty()) << found.size() << " lines, the first: " << found.front();
}

TEST(RepositoryText, CitesOnlyDocumentsInTheRepository) {
  const std::regex outside(R"(\.\./shared|shared/(design|seed))");
  const std::regex cited(R"(docs/[A-Za-z0-9_/.-]+\.md)");
  std::vector<std::string> outside_lines, missing;
  std::set<std::string> documents;
  for (const fs::path& file : source_files()) {
    for (const std::string& line : matching_lines(file, outside)) outside_lines.push_back(line);
    const std::string text = contents(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), cited); it != std::sregex_iterator(); ++it)
      documents.insert(it->str());
  }
  for (const std::string& document : documents)
    if (!fs::exists(source / document)) missing.push_back(document);
  EXPECT_TRUE(outside_lines.empty()) << outside_lines.front();
  EXPECT_TRUE(missing.empty()) << missing.front();
  EXPECT_GT(documents.size(), 3u);  // the search found the citations
}

TEST(RepositoryText, EverySectionOfThePhysicsCitedExists) {
  const std::string physics = contents(source / "docs/physics.md");
  const std::regex section(R"(docs/physics\.md,? sections? (\d+))");
  std::set<std::string> cited;
  for (const fs::path& file : source_files()) {
    const std::string text = contents(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), section); it != std::sregex_iterator(); ++it)
      cited.insert((*it)[1]);
  }
  ASSERT_FALSE(cited.empty());
  for (const std::string& n : cited) EXPECT_NE(physics.find("\n## " + n + ". "), std::string::npos) << "section " << n;
}

// The two engines know nothing of each other (docs/architecture.md): sph/ includes nothing of
// deal.II, reference_fem/ or coupling/; reference_fem/ nothing of sph/ or coupling/.
TEST(RepositoryText, TheTwoEnginesIncludeNothingOfEachOther) {
  const std::regex include(R"(#include\s*[<"]([^>"]+)[>"])");
  auto includes_of = [&](const std::string& folder) {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(source / folder)) {
      const std::string text = contents(entry.path());
      for (auto it = std::sregex_iterator(text.begin(), text.end(), include); it != std::sregex_iterator(); ++it)
        found.push_back(folder + "/" + entry.path().filename().string() + ": " + (*it)[1].str());
    }
    return found;
  };
  std::size_t seen = 0;
  for (const auto& [folder, forbidden] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"sph", {"deal.II/", "reference_fem/", "coupling/", "studies/"}},
           {"reference_fem", {"sph/", "coupling/", "studies/"}}})
    for (const std::string& line : includes_of(folder)) {
      ++seen;
      for (const std::string& prefix : forbidden)
        EXPECT_EQ(line.find(": " + prefix), std::string::npos) << line;
    }
  EXPECT_GT(seen, 20u);  // the includes were found
}

TEST(RepositoryText, TheReadmeIsAnEntryOfAtMost250Lines) {
  const std::string readme = contents(source / "README.md");
  const auto lines = std::count(readme.begin(), readme.end(), '\n');
  EXPECT_LE(lines, 250);
  for (const char* part : {"## Quick start", "bash scripts/quickstart.sh run", "bash scripts/quickstart.sh test",
                           "docs/physics.md", "docs/verification/"})
    EXPECT_NE(readme.find(part), std::string::npos) << part;
}

}  // namespace
