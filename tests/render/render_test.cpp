// Unit tests of the renderer's parts: pixel comparison, ticks, projection, font, plate canvases,
// determinism of 2-D and 3-D output, and the Cairo error path.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "model/xc_traits.hpp"
#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/font.hpp"
#include "render/gl/offscreen_context.hpp"
#include "render/image_diff.hpp"
#include "render/plate.hpp"
#include "render/ski_plates.hpp"
#include "render/xc_plates.hpp"
#include "report/report_input.hpp"

namespace fs = std::filesystem;
using namespace optiline;

namespace {

render::Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  render::Image img;
  img.width = w;
  img.height = h;
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
  return img;
}

TEST(ImageDiff, IdenticalImagesPassWithZeroTolerance) {
  const auto a = solid(7, 5, 10, 20, 30);
  const auto r = render::compare_images(a, a, {0, 0.0});
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.differing, 0);
  EXPECT_EQ(r.pixels, 35);
  EXPECT_EQ(r.max_channel_delta, 0);
}

TEST(ImageDiff, CountsPixelsBeyondTheChannelToleranceOnly) {
  const auto a = solid(10, 10, 100, 100, 100);
  auto b = a;
  b.rgba[0] = 103;         // pixel 0: delta 3
  b.rgba[4 * 5 + 2] = 90;  // pixel 5: delta 10
  auto r = render::compare_images(a, b, {3, 0.0});
  EXPECT_EQ(r.differing, 1);  // delta 3 is within tolerance 3
  EXPECT_EQ(r.max_channel_delta, 10);
  EXPECT_DOUBLE_EQ(r.fraction, 0.01);
  EXPECT_FALSE(r.pass);
  EXPECT_TRUE(render::compare_images(a, b, {3, 0.01}).pass);   // fraction at the limit passes
  EXPECT_FALSE(render::compare_images(a, b, {2, 0.01}).pass);  // now two pixels differ
  EXPECT_TRUE(render::compare_images(a, b, {10, 0.0}).pass);
  // The diff image marks the differing pixel in red.
  EXPECT_EQ(r.diff.rgba[4 * 5 + 0], 230);
  EXPECT_EQ(r.diff.rgba[4 * 5 + 1], 20);
}

TEST(ImageDiff, DifferentSizesNeverPass) {
  const auto r = render::compare_images(solid(4, 4, 0, 0, 0), solid(4, 5, 0, 0, 0), {255, 1.0});
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.pass);
}

TEST(ImageDiff, PngRoundTripIsLossless) {
  render::Image img = solid(3, 2, 0, 0, 0);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>(i * 37);
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // opaque
  const auto back = render::decode_png(render::encode_png(img), "roundtrip");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(ImageDiff, RejectsBytesThatAreNotPng) {
  EXPECT_THROW(render::decode_png("GIF89a....", "x.gif"), core::InputError);
  EXPECT_THROW(render::decode_png(std::string("\x89PNG\r\n\x1a\n", 8) + "garbage", "bad.png"),
               core::InputError);
}

TEST(Ticks, NiceStepsCoverTheRange) {
  const auto t = render::nice_ticks(0, 130, 8);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 20);
  EXPECT_DOUBLE_EQ(t.back(), 120);
  EXPECT_EQ(render::tick_decimals(render::nice_ticks(0, 1, 4)), 2);  // 0.25 steps
  double lo = 12.3, hi = 16.9;
  render::nice_range(lo, hi, 5);
  EXPECT_DOUBLE_EQ(lo, 12);
  EXPECT_DOUBLE_EQ(hi, 17);
  EXPECT_TRUE(render::nice_ticks(1, 1, 5).empty());
}

TEST(Font, BundledFaceLoadsAndMeasuresText) {
  auto s = render::own_surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10), "t");
  auto cr = render::own_context(cairo_create(s.get()), "t");
  const double w = render::text_width(cr.get(), "Gate 12", {20, false, render::palette::kInk});
  const double wb = render::text_width(cr.get(), "Gate 12", {20, true, render::palette::kInk});
  // DejaVu Sans advances at 20 px: deterministic metrics (no hinting).
  EXPECT_GT(w, 60);
  EXPECT_LT(w, 90);
  EXPECT_GE(wb, w);
  EXPECT_EQ(cairo_font_face_get_type(render::bundled_font_face(render::FontWeight::kRegular)),
            CAIRO_FONT_TYPE_FT);
}

TEST(Plate, ErrorsBecomeOutputErrors) {
  render::Plate bad{"bad", "Bad", "", 0, 10, [](cairo_t*) {}};
  EXPECT_THROW(render::render_png(bad), core::OutputError);
  // A drawing that leaves the context in an error state is reported with Cairo's status text.
  render::Plate broken{"broken", "Broken", "", 20, 20, [](cairo_t* cr) { cairo_restore(cr); }};
  try {
    render::render_png(broken);
    FAIL() << "expected OutputError";
  } catch (const core::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("restore"), std::string::npos) << e.what();
  }
}

report::ReportEntry data(const std::string& name) {
  return report::read_result(
      (fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data" / (name + ".json")).string());
}

TEST(Plate, SkiPlatesHaveFixedCanvasesAndRenderDeterministically) {
  const auto e = data("ski-gs-unsymmetric");
  const auto& r = std::get<model::SkiResult>(e.result);
  const auto plates = render::ski_plates(r, "p-");
  ASSERT_EQ(plates.size(), 4u);  // course, speed, convergence, 3-D
  EXPECT_EQ(plates[0].id, "p-course");
  EXPECT_EQ(plates[3].id, "p-slope-3d");
  for (const auto& p : plates) {
    const auto a = render::decode_png(render::render_png(p), p.id);
    EXPECT_EQ(a.width, p.width_px);
    EXPECT_EQ(a.height, p.height_px);
  }
  // Same input, same pixels: a second, independent set of plates (fresh 3-D render).
  const auto again = render::ski_plates(r, "p-");
  EXPECT_EQ(render::render_png(plates[0]), render::render_png(again[0]));
  EXPECT_EQ(render::render_png(plates[3]), render::render_png(again[3]));
}

TEST(Plate, TheIdealLineShowsWhereItCoincidesWithTheOptimalLine) {
  // On gs-unsymmetric the two speed curves coincide along the whole course: drawn under the
  // optimal line the ideal line did not show at all. Its colour (solid, not the lighter gate
  // verticals) must be seen in the speed panel (x 90-1100, y 100-430 on the 1400 x 860 plate).
  const auto e = data("ski-gs-unsymmetric");
  const auto plates = render::ski_plates(std::get<model::SkiResult>(e.result), "");
  ASSERT_EQ(plates[1].id, "speed");
  const auto img = render::decode_png(render::render_png(plates[1]), "speed");
  const render::Rgb blue = render::palette::kReference;
  int seen = 0;
  for (int y = 100; y < 430; ++y) {
    for (int x = 92; x < 1100; ++x) {
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      if (std::abs(p[0] - blue.r * 255) < 25 && std::abs(p[1] - blue.g * 255) < 25 &&
          std::abs(p[2] - blue.b * 255) < 25)
        ++seen;
    }
  }
  EXPECT_GT(seen, 500) << "ideal-line pixels in the speed panel";
}

TEST(Plate, ConvergencePlateOnlyWithASequence) {
  auto r = std::get<model::SkiResult>(data("ski-gs-unsymmetric").result);
  r.convergence.clear();
  EXPECT_EQ(render::ski_plates(r, "").size(), 3u);
}

/** The convergence plate of `r`, decoded. */
render::Image convergence_plate(const model::SkiResult& r) {
  for (const auto& p : render::ski_plates(r, ""))
    if (p.id == "convergence") return render::decode_png(render::render_png(p), p.id);
  ADD_FAILURE() << "no convergence plate";
  return {};
}

/** Pixels of `img` darker than mid-grey in columns [x0, x1). */
int dark_pixels(const render::Image& img, int x0, int x1) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x)
      n += img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4] < 128;
  return n;
}

// Escalations (src/ski/README.md §Honest convergence) are listed in the tables' column, and a
// long not-converged reason wraps inside it. Breaks seen: the reason drawn on one line (it ran
// past the canvas's right edge: 39 dark pixels in the last 12 columns), the escalations' table
// left out.
TEST(Plate, ConvergencePlateListsEscalationsAndWrapsALongReason) {
  auto r = std::get<model::SkiResult>(data("ski-gs-unsymmetric").result);
  const render::Image plain = convergence_plate(r);
  model::SkiConvergenceCheck step;  // a check 0.25% apart (the chain of cycloids' first)
  step.rows_between = 4;
  step.columns = 64;
  step.fine_rows_between = 9;
  step.fine_columns = 127;
  step.time_s = 8.1448;
  step.fine_time_s = 8.1655;
  step.error_estimate_s = 0.0207;
  step.tolerance = 2e-3;
  r.refinement.escalations = std::vector<model::SkiConvergenceCheck>{step, step};
  const render::Image listed = convergence_plate(r);
  ASSERT_EQ(listed.width, plain.width);
  ASSERT_EQ(listed.height, plain.height);
  const int tables_x = plain.width - 540;  // the tables' column (ski_convergence_plate.cpp)
  EXPECT_EQ(dark_pixels(listed, 0, tables_x), dark_pixels(plain, 0, tables_x));  // plot kept
  EXPECT_GT(dark_pixels(listed, tables_x, plain.width),
            dark_pixels(plain, tables_x, plain.width) + 500);  // the table of two steps
  r.refinement.converged = false;
  r.refinement.not_converged =
      "after 2 escalations (rows_between 4 -> 9 -> 19), a finer mesh (rows_between 39, 505 "
      "columns) differs by 0.253%, more than the tolerance 0.2%";
  const render::Image wrapped = convergence_plate(r);
  EXPECT_EQ(dark_pixels(wrapped, wrapped.width - 12, wrapped.width), 0);
}

TEST(Plate, TreePlateOnlyWithASearchTrace) {
  auto s = std::get<model::XcScore>(data("xc-sim-fai").result);
  ASSERT_TRUE(s.search.has_value());
  EXPECT_EQ(render::xc_plates(s, "").size(), 5u);
  s.search.reset();
  const auto plates = render::xc_plates(s, "");
  ASSERT_EQ(plates.size(), 4u);
  for (const auto& p : plates) EXPECT_NE(p.id, "tree");
}

TEST(Plate, TrianglesAreChosenByTypeAndScore) {
  const auto s = std::get<model::XcScore>(data("xc-sim-fai").result);
  const auto* flat = render::best_triangle(s, false);
  const auto* fai = render::best_triangle(s, true);
  ASSERT_NE(flat, nullptr);
  ASSERT_NE(fai, nullptr);
  EXPECT_EQ(fai->type.find("fai") != std::string::npos, true);
  EXPECT_EQ(flat->type.find("fai"), std::string::npos);
  for (const auto& sol : s.solutions) {
    if (sol.found && sol.type.find("fai_triangle") != std::string::npos) {
      EXPECT_GE(fai->score, sol.score);
    }
  }
}

TEST(Plate, TrianglesAndTheirShareComeFromTheScoreNotTheTypeCode) {
  auto s = std::get<model::XcScore>(data("xc-sim-fai").result);
  EXPECT_DOUBLE_EQ(model::fai_min_leg_percent(s), 28);
  const auto* fai = render::best_triangle(s, true);
  ASSERT_NE(fai, nullptr);
  // Type codes mean nothing to the renderer: renamed, the same solutions are chosen.
  for (std::size_t i = 0; i < s.solutions.size(); ++i) {
    s.solutions[i].type = "type" + std::to_string(i);
  }
  ASSERT_NE(render::best_triangle(s, true), nullptr);
  EXPECT_EQ(render::best_triangle(s, true)->score, fai->score);
  ASSERT_NE(render::best_triangle(s, false), nullptr);
  // A league with a 15% shortest-leg rule is drawn against 15%, not a built-in 28%.
  for (auto& sol : s.solutions) {
    if (sol.min_leg_percent > 0) sol.min_leg_percent = 15;
  }
  EXPECT_DOUBLE_EQ(model::fai_min_leg_percent(s), 15);
  bool described = false;
  for (const auto& p : render::xc_plates(s, "")) {
    if (p.id == "triangles") described = p.description.find("15% FAI") != std::string::npos;
  }
  EXPECT_TRUE(described);
  // And a solution is a triangle by its kind: without triangle kinds there is none to draw.
  for (auto& sol : s.solutions) sol.kind = model::XcFlightKind::kOpenDistance;
  EXPECT_EQ(render::best_triangle(s, true), nullptr);
  EXPECT_EQ(render::best_triangle(s, false), nullptr);
  EXPECT_DOUBLE_EQ(model::fai_min_leg_percent(s), 0);
}

TEST(Plate, EmptyResultsStillDrawWithoutNonFiniteValues) {
  // A result with nothing in it (no line, no track) must draw a plate, not crash or emit NaN.
  model::SkiResult ski;
  ski.course.name = "empty";
  for (const auto& p : render::ski_plates(ski, "")) {
    EXPECT_NO_THROW(render::render_png(p)) << p.id;
    EXPECT_EQ(render::render_svg(p).find("nan"), std::string::npos) << p.id;
  }
  model::XcScore xc;
  for (const auto& p : render::xc_plates(xc, "")) {
    EXPECT_NO_THROW(render::render_png(p)) << p.id;
    EXPECT_EQ(render::render_svg(p).find("nan"), std::string::npos) << p.id;
  }
}

TEST(OffscreenContext, RendersAClearColourAndDownsamples) {
  auto ctx = render::gl::create_offscreen_context(8, 6);
  EXPECT_EQ(ctx->width(), 8);
  EXPECT_EQ(ctx->height(), 6);
  EXPECT_FALSE(ctx->renderer().empty());
  // The context is current: a clear colour comes back in every pixel, straight RGBA
  // (0.2 x 255 = 51, 0.6 x 255 = 153, 1.0 -> 255, alpha 1 -> 255).
  glClearColor(0.2f, 0.6f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const render::Image full = ctx->read_pixels();
  ASSERT_EQ(full.rgba.size(), 8u * 6u * 4u);
  for (std::size_t i = 0; i < full.rgba.size(); i += 4) {
    EXPECT_EQ(full.rgba[i + 0], 51) << i;
    EXPECT_EQ(full.rgba[i + 1], 153) << i;
    EXPECT_EQ(full.rgba[i + 2], 255) << i;
    EXPECT_EQ(full.rgba[i + 3], 255) << i;
  }
  const auto img = render::gl::downsample(full, 2);
  EXPECT_EQ(img.width, 4);
  EXPECT_EQ(img.height, 3);
  ASSERT_EQ(img.rgba.size(), 4u * 3u * 4u);
  EXPECT_EQ(img.rgba[0], 51);
  // The box filter averages each 2 x 2 block, rounding half up: 0, 0, 255, 255 -> 128; and it
  // picks the block of its own output pixel (top-left, then the one right of it).
  render::Image pattern{4, 2, std::vector<std::uint8_t>(4 * 2 * 4, 0)};
  for (int x : {0, 1}) pattern.rgba[static_cast<std::size_t>(x) * 4] = 255;         // top row
  for (int x : {2, 3}) pattern.rgba[static_cast<std::size_t>(4 + x) * 4 + 1] = 10;  // bottom
  const auto half = render::gl::downsample(pattern, 2);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  EXPECT_EQ(half.rgba[0], 128);  // (255 + 255 + 0 + 0 + 2) / 4
  EXPECT_EQ(half.rgba[1], 0);
  EXPECT_EQ(half.rgba[4], 0);
  EXPECT_EQ(half.rgba[5], 5);  // (10 + 10 + 2) / 4
  EXPECT_THROW(render::gl::create_offscreen_context(0, 10), core::DeviceError);
}

}  // namespace

namespace {

TEST(Ssim, IdenticalIsOneAndItFallsWithNoise) {
  render::Image a = solid(64, 48, 120, 130, 140);
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    a.rgba[i] = static_cast<std::uint8_t>((i * 7) % 256);  // some texture
  }
  EXPECT_DOUBLE_EQ(render::ssim(a, a), 1.0);
  render::Image b = a;
  for (std::size_t i = 0; i < b.rgba.size(); i += 4 * 3) b.rgba[i + 1] ^= 0x40;
  const double s = render::ssim(a, b);
  EXPECT_LT(s, 0.99);
  EXPECT_GT(s, 0.0);
  EXPECT_EQ(render::ssim(a, solid(64, 47, 0, 0, 0)), 0.0) << "sizes differ";
  // The tolerance uses it: pixels within budget, SSIM bar not met.
  EXPECT_TRUE(render::compare_images(b, a, {255, 0.0}).pass);
  EXPECT_FALSE(render::compare_images(b, a, {255, 0.0, 0.999}).pass);
  EXPECT_TRUE(render::compare_images(a, a, {0, 0.0, 0.999}).pass);
}

TEST(RasteriseSvg, APlatesSvgMatchesItsPngThroughLibrsvg) {
  // Two renderers of the same drawing: Cairo's PNG and librsvg's reading of Cairo's SVG.
  const auto entry = report::read_result(
      (fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data/xc-sim-fai.json").string());
  const auto plates = render::xc_plates(std::get<model::XcScore>(entry.result), "");
  const auto& barogram = plates[3];
  ASSERT_EQ(barogram.id, "barogram");
  const auto png = render::decode_png(render::render_png(barogram), "png");
  const auto svg = render::rasterise_svg(render::render_svg(barogram), "svg");
  ASSERT_EQ(svg.width, png.width);
  ASSERT_EQ(svg.height, png.height);
  EXPECT_GT(render::ssim(svg, png), 0.97);
  const auto r = render::compare_images(svg, png, {24, 0.0});
  EXPECT_LT(r.fraction, 0.02) << render::describe(r, {24, 0.0});
  EXPECT_THROW(render::rasterise_svg("<svg", "bad.svg"), core::InputError);
  EXPECT_THROW(render::rasterise_svg("not svg at all", "bad.svg"), core::InputError);
}

}  // namespace
