#pragma once
// Every page optiline writes, loaded by headless Chromium at phone, tablet and desktop widths in
// one launch: a probe page holds the page in one iframe per width (a frame has its own viewport,
// media queries included, where a headless window is at least 500 px wide) and, when each frame
// has loaded, measures it and writes what it found into its own DOM, which --dump-dom prints.
// Found per width: the page's scroll width; each table that neither fits its box nor scrolls in
// a box of its own, and each that scrolls; broken images; in-page links with no target and the
// files the other links name; headings missing from the contents list. Console lines come from
// Chromium's log, for all widths together.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "report/chromium.hpp"

namespace optiline::test {

/** What one frame width showed. */
struct WidthProbe {
  int viewport_px = -1, scroll_px = -1;  ///< the page's width and its scroll width
  std::vector<std::string> spilled;      ///< tables wider than their box, not in a scroll box
  std::vector<std::string> scrolling;    ///< tables that scroll in their own box
  std::vector<std::string> broken_images, dead_anchors, external_links;
  std::vector<std::string> files;        ///< local files the links name (absolute paths)
  std::vector<std::string> uncontented;  ///< headings with no entry in the contents list
  int images = 0, links = 0, tables = 0;
  bool has_contents = false;
  std::string error;  ///< the probe's own exception, if any
};

/** What the browser saw of one page at every width. */
struct PageProbe {
  int rc = -1;
  std::vector<std::string> console;
  std::map<int, WidthProbe> widths;
  std::string dump;  ///< the probe page's DOM as dumped (for failure messages)
};

/** The phone, tablet and desktop widths every page is checked at. */
inline const std::vector<int>& probe_widths() {
  static const std::vector<int> kWidths{360, 390, 768, 1280};
  return kWidths;
}

inline const char* probe_script() {
  return R"js(
var found = {}, pending = 0;
function label(t) {
  var h = t.querySelector('th') || t.querySelector('td');
  var s = h ? h.textContent.replace(/\s+/g, ' ').trim() : '';
  return 'table "' + s.slice(0, 40) + '"' + (t.id ? ' #' + t.id : '');
}
function inspect(doc, win) {
  var r = {spilled: [], scrolling: [], broken: [], dead: [], files: [], external: [], uncontented: []};
  var root = doc.documentElement;
  r.viewport = root.clientWidth;
  r.scroll = Math.max(root.scrollWidth, doc.body.scrollWidth);
  var tables = doc.querySelectorAll('table');
  r.tables = tables.length;
  for (var i = 0; i < tables.length; i++) {
    var t = tables[i], box = null;
    if (t.offsetWidth === 0) continue;  // not shown (a closed details box)
    for (var a = t.parentElement; a && a !== doc.body; a = a.parentElement) {
      var ox = win.getComputedStyle(a).overflowX;
      if (ox === 'auto' || ox === 'scroll') { box = a; break; }
    }
    if (box) {
      var br = box.getBoundingClientRect();
      if (br.right > r.viewport + 0.5)
        r.spilled.push(label(t) + ': its scroll box reaches ' + Math.round(br.right) + ' px');
      if (t.offsetWidth > box.clientWidth + 0.5)
        r.scrolling.push(label(t) + ': ' + t.offsetWidth + ' px in a ' + box.clientWidth + ' px box');
    } else {
      var p = t.parentElement, ps = win.getComputedStyle(p);
      var inner = p.clientWidth - parseFloat(ps.paddingLeft) - parseFloat(ps.paddingRight);
      if (t.offsetWidth > inner + 0.5)
        r.spilled.push(label(t) + ': ' + t.offsetWidth + ' px in a ' + Math.round(inner) +
                       ' px box, not in a scroll box');
    }
  }
  r.images = doc.images.length;
  for (var j = 0; j < doc.images.length; j++) {
    var im = doc.images[j];
    if (!(im.complete && im.naturalWidth > 0 && im.naturalHeight > 0))
      r.broken.push((im.getAttribute('alt') || '') + ' ' + im.getAttribute('src').slice(0, 60));
  }
  var links = doc.querySelectorAll('a[href]');
  r.links = links.length;
  for (var k = 0; k < links.length; k++) {
    var h = links[k].getAttribute('href');
    if (h.charAt(0) === '#') {
      if (!doc.getElementById(decodeURIComponent(h.slice(1)))) r.dead.push(h);
      continue;
    }
    var u = new URL(h, doc.baseURI);
    if (u.protocol === 'file:') r.files.push(decodeURIComponent(u.pathname));
    else r.external.push(u.href);
  }
  var toc = doc.querySelector('nav.toc');
  r.contents = !!toc;
  if (toc) {
    var listed = {};
    var entries = toc.querySelectorAll('a[href^="#"]');
    for (var m = 0; m < entries.length; m++) listed[entries[m].getAttribute('href').slice(1)] = 1;
    var heads = doc.querySelectorAll('h2, h3');
    for (var n = 0; n < heads.length; n++) {
      var hd = heads[n];
      if (toc.contains(hd)) continue;
      var sec = hd.closest('section[id]');
      var first = sec && sec.querySelector('h2, h3') === hd;
      if (!(hd.id && listed[hd.id]) && !(first && listed[sec.id]))
        r.uncontented.push(hd.textContent.replace(/\s+/g, ' ').trim().slice(0, 60));
    }
  }
  return r;
}
function probe(f) {
  var w = f.getAttribute('data-width');
  try { found[w] = inspect(f.contentDocument, f.contentWindow); }
  catch (e) { found[w] = {error: String(e)}; }
  if (--pending === 0) document.getElementById('found').textContent = JSON.stringify(found);
}
)js";
}

/** Strings of a JSON array (or none). */
inline std::vector<std::string> strings(const nlohmann::json& j, const char* key) {
  std::vector<std::string> v;
  if (j.contains(key)) {
    for (const auto& s : j.at(key)) v.push_back(s.get<std::string>());
  }
  return v;
}

/** Loads `html` at every probe width in one Chromium launch; `work` holds the probe files. */
inline PageProbe probe_page(const std::filesystem::path& html, const std::filesystem::path& work,
                            const std::string& tag) {
  namespace fs = std::filesystem;
  fs::create_directories(work);
  std::string page = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><script>" +
                     std::string(probe_script()) +
                     "pending = " + std::to_string(probe_widths().size()) +
                     ";</script></head><body style=\"margin:0\"><pre id=\"found\"></pre>";
  const std::string url = "file://" + fs::absolute(html).string();
  for (int w : probe_widths()) {
    page += "<iframe data-width=\"" + std::to_string(w) + "\" onload=\"probe(this)\" src=\"" + url +
            "\" style=\"display:block;width:" + std::to_string(w) +
            "px;height:900px;border:0\"></iframe>";
  }
  page += "</body></html>";
  const fs::path probe = work / ("probe-" + tag + ".html");
  core::write_file_atomic(probe, page);
  const fs::path profile = work / ("profile-" + tag), dom = work / (tag + ".dom.html"),
                 log = work / (tag + ".log");
  fs::remove_all(profile);
  PageProbe c;
  // In a subshell: run() merges stderr into its own capture, which must not swallow these.
  c.rc = run("(timeout 120 " + q(chromium()) + chromium_flags(profile.string()) +
             " --allow-file-access-from-files --hide-scrollbars --window-size=1400,1000"
             " --dump-dom " +
             q("file://" + fs::absolute(probe).string()) + " > " + q(dom.string()) + " 2> " +
             q(log.string()) + ")")
             .rc;
  fs::remove_all(profile);
  c.dump = core::read_file(dom, 64u << 20);
  const std::string text = core::read_file(log, 64u << 20);
  static const std::regex kConsole(R"(:CONSOLE[^\]]*\]\s*(.*))");
  for (std::sregex_iterator it(text.begin(), text.end(), kConsole), end; it != end; ++it) {
    c.console.push_back((*it)[1].str());
  }
  const auto a = c.dump.find("<pre id=\"found\">"), b = c.dump.find("</pre>");
  if (a == std::string::npos || b == std::string::npos) return c;
  std::string json = c.dump.substr(a + 16, b - a - 16);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                 {"&gt;", ">"},
                                 {"&nbsp;", "\u00a0"},
                                 {"&amp;", "&"}}) {
    for (auto p = json.find(from); p != std::string::npos; p = json.find(from, p + to.size())) {
      json.replace(p, from.size(), to);
    }
  }
  const auto j = nlohmann::json::parse(json, nullptr, false);
  if (!j.is_object()) return c;
  for (const auto& [width, f] : j.items()) {
    WidthProbe p;
    p.error = f.value("error", "");
    p.viewport_px = f.value("viewport", -1);
    p.scroll_px = f.value("scroll", -1);
    p.spilled = strings(f, "spilled");
    p.scrolling = strings(f, "scrolling");
    p.broken_images = strings(f, "broken");
    p.dead_anchors = strings(f, "dead");
    p.files = strings(f, "files");
    p.external_links = strings(f, "external");
    p.uncontented = strings(f, "uncontented");
    p.images = f.value("images", 0);
    p.links = f.value("links", 0);
    p.tables = f.value("tables", 0);
    p.has_contents = f.value("contents", false);
    c.widths[std::stoi(width)] = p;
  }
  return c;
}

/** What a page must hold at every width, as one line per problem (empty: it holds). A desktop
 *  (1280 px) shows every table whole; narrower, a wide table may scroll in its own box. */
inline std::vector<std::string> page_problems(const PageProbe& c, bool wants_contents) {
  std::vector<std::string> out;
  if (c.rc != 0) out.push_back("chromium exited " + std::to_string(c.rc));
  for (const auto& line : c.console) out.push_back("console: " + line);
  for (int w : probe_widths()) {
    const std::string at = std::to_string(w) + " px: ";
    const auto it = c.widths.find(w);
    if (it == c.widths.end()) {
      out.push_back(at + "the probe did not report (" + c.dump.substr(0, 200) + ")");
      continue;
    }
    const WidthProbe& p = it->second;
    if (!p.error.empty()) out.push_back(at + "probe error " + p.error);
    if (p.viewport_px != w) out.push_back(at + "the frame is " + std::to_string(p.viewport_px));
    if (p.scroll_px > p.viewport_px) {
      out.push_back(at + "the page is " + std::to_string(p.scroll_px) + " px wide");
    }
    for (const auto& s : p.spilled) out.push_back(at + s);
    if (w >= 1280) {
      for (const auto& s : p.scrolling) out.push_back(at + "scrolls on a desktop: " + s);
    }
    for (const auto& s : p.broken_images) out.push_back(at + "broken image " + s);
    for (const auto& s : p.dead_anchors) out.push_back(at + "link to nowhere " + s);
    for (const auto& s : p.external_links) out.push_back(at + "link off the page's files " + s);
    for (const auto& f : p.files) {
      if (!std::filesystem::exists(f)) out.push_back(at + "link to a missing file " + f);
    }
    if (wants_contents && !p.has_contents) out.push_back(at + "no contents list");
    for (const auto& h : p.uncontented) out.push_back(at + "not in the contents: " + h);
  }
  return out;
}

}  // namespace optiline::test
