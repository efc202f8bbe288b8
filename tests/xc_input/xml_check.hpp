#pragma once
/** A small XML 1.0 well-formedness checker for tests: balanced and properly nested elements,
 *  quoted attributes without duplicates, only the five predefined or numeric entities, no raw
 *  '<' or '&' in text, one root element, an optional declaration first. Returns "" when
 *  well-formed, else what is wrong and where. Also counts elements by name. */
#include <cctype>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace optiline::test {

struct XmlCheck {
  std::string error;                    ///< empty when well-formed
  std::map<std::string, int> elements;  ///< element name -> count
  std::string root;                     ///< the root element's name
};

inline XmlCheck check_xml(const std::string& s) {
  XmlCheck r;
  std::vector<std::string> stack;
  std::size_t i = 0;
  const std::size_t n = s.size();
  auto fail = [&](const std::string& what) {
    if (r.error.empty()) r.error = what + " at byte " + std::to_string(i);
  };
  auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '_' || c == '-' ||
           c == '.' || static_cast<unsigned char>(c) >= 0x80;
  };
  auto check_entities = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k) {
      if (s[k] == '<') return fail("raw '<' in text or attribute");
      if (s[k] == '&') {
        const auto semi = s.find(';', k);
        if (semi == std::string::npos || semi > to) return fail("unterminated entity");
        const std::string e = s.substr(k + 1, semi - k - 1);
        static const std::set<std::string> kNamed{"amp", "lt", "gt", "quot", "apos"};
        if (!kNamed.count(e) && !(e.size() > 1 && e[0] == '#'))
          return fail("unknown entity &" + e + ";");
      }
    }
  };
  bool seen_root = false;
  if (s.compare(0, 5, "<?xml") == 0) {
    i = s.find("?>");
    if (i == std::string::npos) return fail("unterminated declaration"), r;
    i += 2;
  }
  while (i < n && r.error.empty()) {
    if (s[i] != '<') {
      const auto next = s.find('<', i);
      const auto end = next == std::string::npos ? n : next;
      if (stack.empty()) {
        for (std::size_t k = i; k < end; ++k) {
          if (!std::isspace(static_cast<unsigned char>(s[k]))) fail("text outside the root");
        }
      }
      check_entities(i, end);
      i = end;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const auto e = s.find("-->", i);
      if (e == std::string::npos) fail("unterminated comment");
      i = e + 3;
      continue;
    }
    const bool closing = i + 1 < n && s[i + 1] == '/';
    std::size_t k = i + (closing ? 2 : 1);
    const std::size_t name0 = k;
    while (k < n && name_char(s[k])) ++k;
    const std::string name = s.substr(name0, k - name0);
    if (name.empty()) {
      fail("empty element name");
      break;
    }
    if (closing) {
      while (k < n && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= n || s[k] != '>') fail("bad end tag");
      if (stack.empty() || stack.back() != name) fail("mismatched </" + name + ">");
      if (!stack.empty()) stack.pop_back();
      i = k + 1;
      continue;
    }
    if (stack.empty()) {
      if (seen_root) fail("second root element");
      seen_root = true;
      r.root = name;
    }
    ++r.elements[name];
    std::set<std::string> attrs;
    bool self_closing = false;
    for (;;) {
      while (k < n && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= n) {
        fail("unterminated start tag");
        break;
      }
      if (s[k] == '>') break;
      if (s[k] == '/' && k + 1 < n && s[k + 1] == '>') {
        self_closing = true;
        ++k;
        break;
      }
      const std::size_t a0 = k;
      while (k < n && name_char(s[k])) ++k;
      const std::string an = s.substr(a0, k - a0);
      if (an.empty() || k >= n || s[k] != '=') {
        fail("bad attribute in <" + name + ">");
        break;
      }
      if (!attrs.insert(an).second) fail("duplicate attribute " + an);
      ++k;
      if (k >= n || (s[k] != '"' && s[k] != '\'')) {
        fail("unquoted attribute " + an);
        break;
      }
      const char q = s[k];
      const auto e = s.find(q, k + 1);
      if (e == std::string::npos) {
        fail("unterminated attribute");
        break;
      }
      check_entities(k + 1, e);
      k = e + 1;
    }
    if (!self_closing) stack.push_back(name);
    i = k + 1;
  }
  if (r.error.empty() && !stack.empty()) r.error = "unclosed <" + stack.back() + ">";
  if (r.error.empty() && !seen_root) r.error = "no root element";
  return r;
}

}  // namespace optiline::test
