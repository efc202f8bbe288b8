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

PlateSetDiff compare_plate_folders(const fs::path& actual, const fs::path& expected,
                                   const DiffTolerance& tol, const fs::path& gallery) {
  const auto a = plate_files(plate_folder(actual));
  const auto e = plate_files(plate_folder(expected));
  PlateSetDiff out;
  struct Shown {
    std::string name;
    Image actual, expected;
    DiffResult result;
  };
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
  if (gallery.empty()) return out;
  std::error_code ec;
  fs::create_directories(gallery, ec);
  if (ec) throw core::OutputError("cannot create " + gallery.string() + ": " + ec.message());
  std::string html =
      "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
      "<title>optiline diff</title><style>body{font:14px sans-serif;margin:16px}"
      "td{vertical-align:top;padding:4px}img{max-width:32vw;height:auto;border:1px solid #ccc}"
      ".bad{color:#b00}</style></head><body><h1>optiline diff</h1><p>" +
      core::xml_escape(plate_folder(actual).string()) + " (actual) against " +
      core::xml_escape(plate_folder(expected).string()) +
      " (reference): " + std::to_string(out.compared.size()) + " compared, " +
      std::to_string(shown.size()) + " differ, " + std::to_string(out.missing.size()) +
      " missing, " + std::to_string(out.extra.size()) + " extra.</p>";
  for (const auto& m : out.missing)
    html += "<p class=\"bad\">missing: " + core::xml_escape(m) + "</p>";
  for (const auto& x : out.extra) html += "<p class=\"bad\">extra: " + core::xml_escape(x) + "</p>";
  html += "<table><tr><th>plate</th><th>actual</th><th>reference</th><th>difference</th></tr>";
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const auto& s = shown[i];
    const std::string stem = std::to_string(i + 1);
    core::write_file_atomic(gallery / (stem + "-actual.png"), encode_png(s.actual));
    core::write_file_atomic(gallery / (stem + "-expected.png"), encode_png(s.expected));
    if (s.result.same_size) {
      core::write_file_atomic(gallery / (stem + "-diff.png"), encode_png(s.result.diff));
    }
    html += "<tr><td>" + core::xml_escape(s.name) + "<br><small>" +
            core::xml_escape(describe(s.result, tol)) + "</small></td><td><img src=\"" + stem +
            "-actual.png\"></td><td><img src=\"" + stem + "-expected.png\"></td><td>" +
            (s.result.same_size ? "<img src=\"" + stem + "-diff.png\">" : "sizes differ") +
            "</td></tr>";
  }
  html += "</table></body></html>\n";
  core::write_file_atomic(gallery / "index.html", html);
  return out;
}

}  // namespace optiline::render
