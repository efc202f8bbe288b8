// `optiline diff A B`: the golden tests' image comparison as a command, for users' own tests.
// A and B are two PNG files, two SVG files (rasterised with librsvg at B's size), or two
// folders: report folders (their plates/), plates/ folders or any folders of PNG and SVG plates,
// matched by file name. Exit 0 when everything is within tolerance, 1 when something differs or a
// plate is missing or extra, 2 on bad input (a path that does not exist, a folder against an
// image, a folder side with no plates: nothing compared never passes). The pixel count decides
// unless --min-ssim is given alone; then the SSIM does, and --channel-tol or --max-fraction
// beside it asks for both.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "render/folder_diff.hpp"
#include "render/image_diff.hpp"

namespace optiline::cli {
namespace {

namespace fs = std::filesystem;

struct DiffArgs {
  std::string actual, expected, output;
  int channel_tol = 0;
  double max_fraction = 0;
  double min_ssim = 0;
};

render::Image load_image(const std::string& path, int w = 0, int h = 0) {
  if (fs::path(path).extension() == ".svg") {
    return render::rasterise_svg(core::read_file(path, 256u << 20), path, w, h);
  }
  return render::read_png(path);
}

int diff_files(const DiffArgs& args, const render::DiffTolerance& tol) {
  const render::Image b = load_image(args.expected);
  const render::Image a = load_image(args.actual, b.width, b.height);
  const render::DiffResult r = render::compare_images(a, b, tol);
  if (!args.output.empty()) core::write_file_atomic(args.output, render::encode_png(r.diff));
  std::printf("%s: %s\n", r.pass ? "within tolerance" : "DIFFERENT",
              render::describe(r, tol).c_str());
  return r.pass ? 0 : static_cast<int>(core::ExitCode::kNegative);
}

int diff_folders(const DiffArgs& args, const render::DiffTolerance& tol) {
  const auto d = render::compare_plate_folders(args.actual, args.expected, tol, args.output);
  std::size_t differ = 0;
  for (const auto& p : d.compared) {
    if (!p.result.pass) ++differ;
    std::printf("%-10s %s: %s\n", p.result.pass ? "same" : "DIFFERENT", p.name.c_str(),
                render::describe(p.result, tol).c_str());
  }
  for (const auto& m : d.missing)
    std::printf("%-10s %s (in the reference only)\n", "MISSING", m.c_str());
  for (const auto& x : d.extra)
    std::printf("%-10s %s (not in the reference)\n", "EXTRA", x.c_str());
  std::printf("%s: %zu plate(s) compared, %zu differ, %zu missing, %zu extra\n",
              d.pass() ? "within tolerance" : "DIFFERENT", d.compared.size(), differ,
              d.missing.size(), d.extra.size());
  if (!args.output.empty()) std::printf("gallery: %s/index.html\n", args.output.c_str());
  return d.pass() ? 0 : static_cast<int>(core::ExitCode::kNegative);
}

CommandRun configure_diff(CLI::App& app) {
  auto args = std::make_shared<DiffArgs>();
  app.add_option("A", args->actual, "image (PNG or SVG) or folder of plates to check")->required();
  app.add_option("B", args->expected, "reference image or folder (report folder, plates/ folder)")
      ->required();
  CLI::Option* channel_tol =
      app.add_option("--channel-tol", args->channel_tol,
                     "largest per-channel difference (0-255) that still counts as equal")
          ->default_str("0")
          ->check(CLI::Range(0, 255));
  CLI::Option* max_fraction =
      app.add_option("--max-fraction", args->max_fraction,
                     "largest fraction (0-1) of pixels allowed to differ beyond --channel-tol")
          ->default_str("0")
          ->check(CLI::Range(0.0, 1.0));
  app.add_option("--min-ssim", args->min_ssim,
                 "pass on a mean structural similarity (SSIM, 0-1) of at least this instead of "
                 "the pixel count; with --channel-tol or --max-fraction too, both must hold "
                 "(0: not checked)")
      ->default_str("0")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("-o,--output", args->output,
                 "files: write a diff image (faded A, differing pixels red); folders: write a "
                 "gallery of the differences (DIR/index.html)");
  return [args, channel_tol, max_fraction]() {
    render::DiffTolerance tol{args->channel_tol, args->max_fraction, args->min_ssim};
    tol.check_pixels = channel_tol->count() > 0 || max_fraction->count() > 0;
    std::error_code ec;
    // Each side named by its own fault: a missing reference folder is the reference's.
    for (const std::string* path : {&args->actual, &args->expected}) {
      if (!fs::exists(*path, ec)) {
        throw core::InputError(
            *path, std::string("no such ") + (path == &args->actual ? "image or folder to check"
                                                                    : "reference image or folder"));
      }
    }
    auto is_set = [&ec](const std::string& path) {
      return fs::is_directory(path, ec) || fs::path(path).extension() == ".html";
    };
    const bool set_a = is_set(args->actual), set_b = is_set(args->expected);
    if (set_a != set_b) {
      throw core::InputError(args->actual,
                             std::string("is ") + (set_a ? "a folder" : "an image") + " but " +
                                 args->expected + " is " + (set_b ? "a folder" : "an image") +
                                 ": compare a folder (or report.html) with a folder, or an "
                                 "image with an image");
    }
    return set_a ? diff_folders(*args, tol) : diff_files(*args, tol);
  };
}

const int registered_diff = register_command(
    {"diff", "compare images, or folders and reports of plates (PNG, SVG), with a tolerance",
     configure_diff, 70});

}  // namespace
}  // namespace optiline::cli
