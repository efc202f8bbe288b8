#pragma once
// What a printed page must carry of its HTML, compared as text: the words of every table cell
// (a cut column, a collapsed box or a clipped cell loses its words) and whole captions (a
// caption cut short with "…" is not whole). Used on Chromium's print of a page and on the
// report's own PDF, both read back with pdftotext.
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace optiline::test {

/** `html` with its tags removed and the entities the report writes decoded. */
inline std::string html_text(const std::string& html) {
  static const std::regex kTag("<[^>]*>");
  std::string s = std::regex_replace(html, kTag, " ");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                 {"&gt;", ">"},
                                 {"&quot;", "\""},
                                 {"&#39;", "'"},
                                 {"&apos;", "'"},
                                 {"&amp;", "&"}}) {
    for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) {
      s.replace(p, from.size(), to);
    }
  }
  return s;
}

/** `text` with every run of white space one space, trimmed. */
inline std::string one_line(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string w; in >> w;) out += (out.empty() ? "" : " ") + w;
  return out;
}

/** Words of `text`, with how often each occurs. A word ends at white space and after a dash,
 *  where a browser may break a line ("G7–finish", "86-11036"). */
inline std::map<std::string, int> words(std::string text) {
  for (const std::string dash : {"-", "–"}) {
    for (auto p = text.find(dash); p != std::string::npos;
         p = text.find(dash, p + dash.size() + 1)) {
      text.insert(p + dash.size(), " ");
    }
  }
  std::map<std::string, int> n;
  std::istringstream in(text);
  for (std::string w; in >> w;) ++n[w];
  return n;
}

/** Words of the table cells of `html` that `printed` holds fewer times than the cells do, each
 *  as "word (n in the cells, printed m)". */
inline std::vector<std::string> unprinted_cell_words(const std::string& html,
                                                     const std::string& printed) {
  static const std::regex kCell(R"(<t[dh][ >][^]*?</t[dh]>)");
  std::string cells;
  for (std::sregex_iterator it(html.begin(), html.end(), kCell), end; it != end; ++it) {
    cells += " " + it->str();
  }
  const auto have = words(printed);
  std::vector<std::string> out;
  for (const auto& [w, n] : words(html_text(cells))) {
    const auto it = have.find(w);
    const int got = it == have.end() ? 0 : it->second;
    if (got < n) {
      out.push_back(w + " (" + std::to_string(n) + " in the cells, printed " + std::to_string(got) +
                    ")");
    }
  }
  return out;
}

/** The HTML between the first `from` and the next `to` after it ("" when either is absent). */
inline std::string html_between(const std::string& html, const std::string& from,
                                const std::string& to) {
  const auto a = html.find(from);
  if (a == std::string::npos) return "";
  const auto b = html.find(to, a);
  return b == std::string::npos ? "" : html.substr(a, b - a);
}

}  // namespace optiline::test
