#include "render/folder_diff.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <system_error>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace optiline::render {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxImageBytes = 256u << 20;

/** The plate files of a folder, by name. */
std::map<std::string, fs::path> plate_files(const fs::path& dir) {
  std::map<std::string, fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const auto ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".png" || ext == ".svg")) {
      files[e.path().filename().string()] = e.path();
    }
  }
  if (ec) throw core::InputError(dir.string(), "cannot list the folder: " + ec.message());
  return files;
}

/** Loads one plate; an SVG is rasterised at (w, h) when given, else at its own size. */
Image load_plate(const fs::path& p, int w = 0, int h = 0) {
  const std::string bytes = core::read_file(p, kMaxImageBytes);
  if (p.extension() == ".svg") return rasterise_svg(bytes, p.string(), w, h);
  return decode_png(bytes, p.string());
}

}  // namespace

bool PlateSetDiff::pass() const {
  if (!missing.empty() || !extra.empty()) return false;
  return std::all_of(compared.begin(), compared.end(),
                     [](const PlateDiff& d) { return d.result.pass; });
}

fs::path plate_folder(const fs::path& path) {
  std::error_code ec;
  fs::path dir = path;
  if (fs::is_regular_file(path, ec) && path.extension() == ".html") dir = path.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) throw core::InputError(path.string(), "not a folder");
  if (fs::is_directory(dir / "plates", ec)) return dir / "plates";
  return dir;
}

namespace {

/** One plate of the gallery: what both sides look like and what the comparison found. */
struct Shown {
  std::string name;
  Image actual, expected;
  DiffResult result;
};

/** One image of the gallery, linked to itself at full size. */
std::string figure(const std::string& file, const std::string& caption, const Image& img,
                   const std::string& plate) {
  return "<figure><a href=\"" + file + "\"><img src=\"" + file + "\" alt=\"" +
         core::xml_escape(caption + ", " + plate) + "\" width=\"" + std::to_string(img.width) +
         "\" height=\"" + std::to_string(img.height) + "\"></a><figcaption><a href=\"" + file +
         "\">" + caption + "</a> (full size)</figcaption></figure>";
}

/** Writes gallery/index.html and its images. The page is one column of plates, each with its
 *  three images side by side as far as they fit (one below the other on a phone), never wider
 *  than the window; every image links to itself at full size. */
void write_gallery(const fs::path& gallery, const fs::path& actual, const fs::path& expected,
                   const PlateSetDiff& out, const std::vector<Shown>& shown,
                   const DiffTolerance& tol) {
  std::error_code ec;
  fs::create_directories(gallery, ec);
  if (ec) throw core::OutputError("cannot create " + gallery.string() + ": " + ec.message());
  std::string html =
      "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
      "<title>optiline diff</title><style>*{box-sizing:border-box}"
      "body{font:14px/1.4 sans-serif;margin:0 auto;padding:16px;max-width:1280px}"
      "h1,h2,p{overflow-wrap:anywhere}h2{font-size:16px;margin:0 0 4px}"
      "section{border-top:1px solid #ccc;padding:12px 0}"
      ".shots{display:grid;grid-template-columns:repeat(auto-fit,minmax(min(100%,240px),1fr));"
      "gap:8px}figure{margin:0;min-width:0}figcaption{color:#555;font-size:13px}"
      "img{display:block;width:100%;height:auto;border:1px solid #ccc}.bad{color:#b00}"
      "</style></head><body><h1>optiline diff</h1><p>" +
      core::xml_escape(actual.string()) + " (actual) against " +
      core::xml_escape(expected.string()) + " (reference): " + std::to_string(out.compared.size()) +
      " compared, " + std::to_string(shown.size()) + " differ, " +
      std::to_string(out.missing.size()) + " missing, " + std::to_string(out.extra.size()) +
      " extra.</p>";
  for (const auto& m : out.missing)
    html += "<p class=\"bad\">missing: " + core::xml_escape(m) + "</p>";
  for (const auto& x : out.extra) html += "<p class=\"bad\">extra: " + core::xml_escape(x) + "</p>";
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const auto& s = shown[i];
    const std::string stem = std::to_string(i + 1);
    const std::string name = core::xml_escape(s.name);
    core::write_file_atomic(gallery / (stem + "-actual.png"), encode_png(s.actual));
    core::write_file_atomic(gallery / (stem + "-expected.png"), encode_png(s.expected));
    html += "<section><h2>" + name + "</h2><p>" + core::xml_escape(describe(s.result, tol)) +
            "</p><div class=\"shots\">" + figure(stem + "-actual.png", "actual", s.actual, name) +
            figure(stem + "-expected.png", "reference", s.expected, name);
    if (s.result.same_size) {
      core::write_file_atomic(gallery / (stem + "-diff.png"), encode_png(s.result.diff));
      html += figure(stem + "-diff.png", "difference (differing pixels red)", s.result.diff, name);
    } else {
      html += "<figure><figcaption>sizes differ: no difference image</figcaption></figure>";
    }
    html += "</div></section>";
  }
  html += "</body></html>\n";
  core::write_file_atomic(gallery / "index.html", html);
}

}  // namespace

PlateSetDiff compare_plate_folders(const fs::path& actual, const fs::path& expected,
                                   const DiffTolerance& tol, const fs::path& gallery) {
  const fs::path actual_dir = plate_folder(actual), expected_dir = plate_folder(expected);
  const auto a = plate_files(actual_dir);
  const auto e = plate_files(expected_dir);
  // Nothing to compare is an error, not a pass: a wrong reference path must not look green.
  std::vector<std::string> empty;
  for (const auto* side : {&e, &a}) {
    if (side->empty()) empty.push_back((side == &e ? expected_dir : actual_dir).string());
  }
  if (!empty.empty()) {
    throw core::InputError("", "no plates found in " + empty.front() +
                                   (empty.size() > 1 ? " nor in " + empty.back() : "") +
                                   " (expected *.png or *.svg files)");
  }
  PlateSetDiff out;
  std::vector<Shown> shown;
  for (const auto& [name, path] : e) {
    const auto it = a.find(name);
    if (it == a.end()) {
      out.missing.push_back(name);
      continue;
    }
    const Image ref = load_plate(path);
    // Both SVGs at the reference's size, so a changed canvas size shows as a difference in
    // pixels, not as a rasteriser error.
    const Image act = load_plate(it->second, ref.width, ref.height);
    DiffResult r = compare_images(act, ref, tol);
    if (!r.pass && !gallery.empty()) shown.push_back({name, act, ref, r});
    r.diff = {};  // the figures stay; the picture lives in the gallery
    out.compared.push_back({name, std::move(r)});
  }
  for (const auto& [name, path] : a) {
    if (!e.count(name)) out.extra.push_back(name);
  }
  if (!gallery.empty()) write_gallery(gallery, actual_dir, expected_dir, out, shown, tol);
  return out;
}

}  // namespace optiline::render
