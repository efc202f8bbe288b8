// Golden-image tests (Mapnik test/visual, VTK vtkTesting style): every plate of every committed
// result JSON in tests/render/data (ski results, with and without athletes' runs, XC scores and
// ski sweeps) is rendered and compared with its reference image
// tests/render/goldens/<case>-<plate>-<w>x<h>.<backend>.png, decoded RGBA against a per-channel
// tolerance and a maximum fraction of differing pixels from tests/render/tolerances.json.
// A missing golden FAILS; goldens are written only by `cmake --build <dir> --target
// bless-goldens` (refused under CI). On failure the actual, golden and diff images and an HTML
// gallery land in the build folder. A golden test never runs a solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "model/ski_sweep.hpp"
#include "render/image_diff.hpp"
#include "render/plate.hpp"
#include "render/ski_plates.hpp"
#include "render/ski_sweep_plate.hpp"
#include "render/xc_plates.hpp"
#include "report/report_input.hpp"

namespace fs = std::filesystem;
using namespace optiline;

namespace {

const fs::path kSource = fs::path(OPTILINE_SOURCE_DIR) / "tests" / "render";
const fs::path kOut = fs::path(OPTILINE_TEST_OUT);

struct Failure {
  std::string name, figures;
};
std::vector<Failure>& failures() {
  static std::vector<Failure> f;
  return f;
}

render::DiffTolerance tolerance(bool three_d) {
  const auto j = nlohmann::json::parse(core::read_file(kSource / "tolerances.json", 1 << 20));
  const auto& t = j.at(three_d ? "3d" : "2d");
  return {t.at("channel_tol").get<int>(), t.at("max_fraction").get<double>()};
}

std::vector<std::string> cases() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kSource / "data")) {
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<render::Plate> plates_of(const std::string& name) {
  const fs::path file = kSource / "data" / (name + ".json");
  // A sweep is not a report input: its one plate is drawn from the sweep JSON itself.
  const auto j = nlohmann::json::parse(core::read_file(file, 64 << 20));
  if (j.value("format", "") == model::SkiSweep{}.format) {
    return {render::ski_sweep_plate(j.get<model::SkiSweep>())};
  }
  const auto entry = report::read_result(file.string());
  if (const auto* ski = std::get_if<model::SkiResult>(&entry.result)) {
    return render::ski_plates(*ski, "");
  }
  return render::xc_plates(std::get<model::XcScore>(entry.result), "");
}

bool is_3d(const render::Plate& p) { return p.kind == render::PlateKind::k3d; }

std::string golden_name(const std::string& name, const render::Plate& p) {
  return name + "-" + p.id + "-" + std::to_string(p.width_px) + "x" + std::to_string(p.height_px) +
         (is_3d(p) ? ".osmesa" : ".cairo") + ".png";
}

bool blessing() {
  const char* b = std::getenv("OPTILINE_BLESS_GOLDENS");
  return b && std::string(b) == "1";
}

/** Writes the failure gallery after all tests: one row per failing plate. */
class GalleryWriter : public ::testing::Environment {
 public:
  void TearDown() override {
    if (failures().empty()) return;
    std::string html =
        "<!DOCTYPE html><meta charset=utf-8><title>golden failures</title><style>body{font:14px "
        "sans-serif}img{width:32%;border:1px solid #ccc}</style><h1>Golden-image failures</h1>"
        "<p>actual | golden | diff (differing pixels red)</p>";
    for (const auto& f : failures()) {
      html += "<h2>" + f.name + "</h2><p>" + f.figures + "</p><img src=\"" + f.name +
              ".actual.png\"><img src=\"" + f.name + ".golden.png\"><img src=\"" + f.name +
              ".diff.png\">";
    }
    core::write_file_atomic(kOut / "gallery.html", html);
    std::fprintf(stderr, "golden failures: see %s\n", (kOut / "gallery.html").c_str());
  }
};
[[maybe_unused]] const auto* const kGallery =
    ::testing::AddGlobalTestEnvironment(new GalleryWriter);

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, EveryPlateMatchesItsReferenceImage) {
  const std::string name = GetParam();
  fs::create_directories(kOut);
  const auto plates = plates_of(name);
  ASSERT_FALSE(plates.empty());
  for (const auto& plate : plates) {
    SCOPED_TRACE(plate.id);
    const std::string file = golden_name(name, plate);
    const fs::path golden = kSource / "goldens" / file;
    const std::string png = render::render_png(plate);
    if (blessing()) {
      ASSERT_EQ(std::getenv("CI"), nullptr) << "refusing to bless goldens under CI";
      core::write_file_atomic(golden, png);
      std::printf("blessed %s\n", golden.c_str());
      continue;
    }
    ASSERT_TRUE(fs::exists(golden))
        << "missing golden " << golden
        << " (goldens are never written by the test; review the plate, then run the "
           "bless-goldens target)";
    const render::Image actual = render::decode_png(png, file);
    const render::Image expected = render::read_png(golden.string());
    const auto tol = tolerance(is_3d(plate));
    const auto r = render::compare_images(actual, expected, tol);
    if (!r.pass) {
      const std::string stem = (kOut / file).replace_extension("").string();
      core::write_file_atomic(stem + ".actual.png", png);
      core::write_file_atomic(stem + ".golden.png", core::read_file(golden, 64 << 20));
      core::write_file_atomic(stem + ".diff.png", render::encode_png(r.diff));
      failures().push_back({fs::path(stem).filename().string(), render::describe(r, tol)});
    }
    EXPECT_TRUE(r.pass) << file << ": " << render::describe(r, tol);
  }
}

std::string case_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string n = p.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(cases()), case_name);

/** Base64 payloads (embedded images) removed, so text checks see only the SVG markup. */
std::string markup_only(const std::string& svg) {
  // A plain scan: std::regex recurses per character and overflows the stack on long payloads.
  std::string out;
  out.reserve(svg.size());
  std::size_t pos = 0;
  for (auto at = svg.find("base64,"); at != std::string::npos; at = svg.find("base64,", pos)) {
    out.append(svg, pos, at + 7 - pos);
    pos = svg.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=",
                                at + 7);
    if (pos == std::string::npos) return out;
  }
  out.append(svg, pos, std::string::npos);
  return out;
}

std::size_t count(const std::string& s, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = s.find(needle); pos != std::string::npos; pos = s.find(needle, pos + 1)) ++n;
  return n;
}

class SvgStructure : public ::testing::TestWithParam<std::string> {};

TEST_P(SvgStructure, EveryPlateIsWellFormedSvgOfItsSize) {
  for (const auto& plate : plates_of(GetParam())) {
    SCOPED_TRACE(plate.id);
    const std::string svg = render::render_svg(plate);
    const std::string markup = markup_only(svg);
    ASSERT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(markup.find("width=\"" + std::to_string(plate.width_px) + "px\""), std::string::npos);
    EXPECT_NE(markup.find("height=\"" + std::to_string(plate.height_px) + "px\""),
              std::string::npos);
    EXPECT_NE(markup.find("viewBox=\"0 0 " + std::to_string(plate.width_px) + " " +
                          std::to_string(plate.height_px) + "\""),
              std::string::npos);
    EXPECT_NE(markup.find("</svg>"), std::string::npos);
    // No non-finite coordinate ever reaches the file.
    std::string lower = markup;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    EXPECT_EQ(lower.find("nan"), std::string::npos);
    EXPECT_EQ(lower.find("inf"), std::string::npos);
    // Text is drawn as glyphs (<use> of glyph symbols); drawings are paths.
    EXPECT_GT(count(markup, "<use"), 40u) << "title, labels and legend text";
    EXPECT_GT(count(markup, "<path"), 20u);
    // 3-D plates embed exactly one rendered image; 2-D plates none, except a terrain course's
    // top views, whose shaded relief is an image under the vectors (one per strip).
    if (GetParam().find("terrain") != std::string::npos &&
        (plate.id == "course" || plate.id == "runs-course")) {
      EXPECT_GE(count(markup, "<image"), 1u);
    } else {
      EXPECT_EQ(count(markup, "<image"), is_3d(plate) ? 1u : 0u);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, SvgStructure, ::testing::ValuesIn(cases()), case_name);

}  // namespace
