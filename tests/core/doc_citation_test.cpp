// Citations of the design notes resolve. Code and docs cite a note's section as the note's path,
// "README.md", a space, a section sign (U+00A7) and the heading, all on one line or the heading
// at the start of the next line's text; the heading ends at the first `)`, `,`, `;`, backtick or
// double quote, at a full stop or colon followed by a space or ending the line, or at the end of
// the line. The other form (the note's path, a comma and the heading in double quotes), for a
// heading that holds such a character, is checked too. Every cited heading must be a level-2 or
// level-3 heading of that note, which must exist. The specifications the project was built from are
// not in the repository, so nothing may cite them by file name.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot(OPTILINE_SOURCE_DIR);
/** The section sign in UTF-8 (written as bytes, so this file cites nothing). */
const std::string kSign = "\xc2\xa7";

/** The folders whose files are scanned, and the top-level README. */
std::vector<fs::path> scanned_files() {
  std::vector<fs::path> files{kRoot / "README.md"};
  for (const char* dir : {"src", "render", "kernels", "tests", "templates"}) {
    for (const auto& e : fs::recursive_directory_iterator(kRoot / dir)) {
      if (e.is_regular_file() && e.file_size() < (4u << 20)) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/** The lines of a text file; empty for a binary one (a NUL byte). */
std::vector<std::string> text_lines(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  if (all.find('\0') != std::string::npos) return {};
  std::vector<std::string> lines;
  std::istringstream is(all);
  for (std::string line; std::getline(is, line);) lines.push_back(line);
  return lines;
}

/** The `## ` and `### ` headings of a note (empty set: no such file). */
const std::set<std::string>* headings(const fs::path& note) {
  static std::map<fs::path, std::set<std::string>> cache;
  static std::set<fs::path> missing;
  if (missing.count(note)) return nullptr;
  if (auto it = cache.find(note); it != cache.end()) return &it->second;
  if (!fs::is_regular_file(note)) {
    missing.insert(note);
    return nullptr;
  }
  std::set<std::string> h;
  for (std::string line : text_lines(note)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    for (const char* prefix : {"## ", "### "}) {
      if (line.rfind(prefix, 0) == 0) h.insert(line.substr(std::string(prefix).size()));
    }
  }
  return &(cache[note] = std::move(h));
}

/** The cited heading: the text after the section sign up to where a heading ends (see top). */
std::string cited_heading(const std::string& rest) {
  std::size_t end = rest.find_first_of("),;`\"");
  std::string h = rest.substr(0, end);
  for (std::size_t dot = h.find_first_of(".:"); dot != std::string::npos;
       dot = h.find_first_of(".:", dot + 1)) {
    if (dot + 1 == h.size() || h[dot + 1] == ' ') {
      h.resize(dot);
      break;
    }
  }
  while (!h.empty() && (h.back() == ' ' || h.back() == '\r')) h.pop_back();
  if (h.size() >= 2 && h.compare(h.size() - 2, 2, "*/") == 0) h.resize(h.size() - 2);
  while (!h.empty() && h.back() == ' ') h.pop_back();
  return h;
}

/** The text of a comment line: without its indentation and its comment marker. */
std::string comment_text(const std::string& line) {
  static const std::regex marker(R"(^\s*(///<|//+|/\*\*|\*|#|<!--)?\s*)");
  return std::regex_replace(line, marker, "", std::regex_constants::format_first_only);
}

/** Whether a line ends with a note's file name, its heading then starting the next line. */
bool ends_with_note(std::string line) {
  while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
  return line.size() >= 9 && line.compare(line.size() - 9, 9, "README.md") == 0;
}

/** A section sign that follows no note's file name (on its line, or ending the line before):
 *  "" when every sign on line n does. */
std::string stray_sign(const std::vector<std::string>& lines, std::size_t n) {
  const std::string& line = lines[n];
  if (line.find(kSign) == std::string::npos) return "";  // (the regex below is slow: most lines)
  const std::size_t text_at = line.size() - comment_text(line).size();
  for (std::size_t at = line.find(kSign); at != std::string::npos; at = line.find(kSign, at + 1)) {
    const bool after_note = at >= 10 && line.compare(at - 10, 10, "README.md ") == 0;
    const bool continues = at == text_at && n > 0 && ends_with_note(lines[n - 1]);
    if (!after_note && !continues) return "a section sign that follows no note's README.md";
  }
  return "";
}

/** "file:line: what" for every citation in the scanned files that does not resolve. */
std::vector<std::string> unresolved_citations(int* checked) {
  const std::regex section(std::string(R"(([A-Za-z0-9_./-]*)README\.md )") + kSign +
                           R"(([^\s`].*))");
  const std::regex quoted(R"(([A-Za-z0-9_./-]*)README\.md, \"([^\"]+)\")");
  std::vector<std::string> bad;
  for (const fs::path& file : scanned_files()) {
    const auto lines = text_lines(file);
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const auto check = [&](const std::string& dir, const std::string& heading) {
        ++*checked;
        const fs::path note = kRoot / (dir + "README.md");
        const auto* h = headings(note);
        const std::string where = fs::relative(file, kRoot).string() + ":" + std::to_string(n + 1) +
                                  ": " + dir + "README.md ";
        if (h == nullptr) {
          bad.push_back(where + "(no such note)");
        } else if (!h->count(heading)) {
          bad.push_back(where + "has no heading \"" + heading + "\"");
        }
      };
      std::string line = lines[n];
      if (ends_with_note(line) && n + 1 < lines.size()) line += " " + comment_text(lines[n + 1]);
      if (const std::string stray = stray_sign(lines, n); !stray.empty()) {
        bad.push_back(fs::relative(file, kRoot).string() + ":" + std::to_string(n + 1) + ": " +
                      stray);
      }
      if (line.find("README.md") == std::string::npos) continue;  // no citation: skip the regexes
      for (std::sregex_iterator it(line.begin(), line.end(), section), e; it != e; ++it) {
        check((*it)[1].str(), cited_heading((*it)[2].str()));
      }
      for (std::sregex_iterator it(line.begin(), line.end(), quoted), e; it != e; ++it) {
        check((*it)[1].str(), (*it)[2].str());
      }
    }
  }
  return bad;
}

std::string join(const std::vector<std::string>& v) {
  std::ostringstream s;
  for (const auto& x : v) s << "\n  " << x;
  return s.str();
}

TEST(DocCitations, EveryCitedSectionIsAHeadingOfItsNote) {
  int checked = 0;
  const auto bad = unresolved_citations(&checked);
  EXPECT_TRUE(bad.empty()) << "citations that do not resolve:" << join(bad);
  EXPECT_GT(checked, 50);  // the scan found the citations (there are about 60)
}

TEST(DocCitations, HeadingEndsWhereTheCitationTextGoesOn) {
  EXPECT_EQ(cited_heading("Athlete runs), read from"), "Athlete runs");
  EXPECT_EQ(cited_heading("Course file, format \"x\""), "Course file");
  EXPECT_EQ(cited_heading("Mesh."), "Mesh");
  EXPECT_EQ(cited_heading("Mesh. Then"), "Mesh");
  EXPECT_EQ(cited_heading("Mesh: node coordinates"), "Mesh");
  EXPECT_EQ(cited_heading("Coaching:"), "Coaching");
  EXPECT_EQ(cited_heading("Carved-turn check"), "Carved-turn check");
  EXPECT_EQ(cited_heading("Result */"), "Result");
  EXPECT_EQ(cited_heading("Rule sets; the rest"), "Rule sets");
}

TEST(DocCitations, NothingCitesTheSpecificationsOutsideTheRepository) {
  // The file names are built so that this file does not contain them.
  const std::regex spec(std::string(R"(\b(SKI|XC|STYLE))") + R"(\.md\b)");
  std::vector<std::string> found;
  for (const fs::path& file : scanned_files()) {
    const auto lines = text_lines(file);
    for (std::size_t n = 0; n < lines.size(); ++n) {
      std::smatch m;
      if (lines[n].find(".md") != std::string::npos && std::regex_search(lines[n], m, spec)) {
        found.push_back(fs::relative(file, kRoot).string() + ":" + std::to_string(n + 1) + ": " +
                        m[0].str());
      }
    }
  }
  EXPECT_TRUE(found.empty()) << "cite the design note in the repository or the paper instead:"
                             << join(found);
}

}  // namespace
