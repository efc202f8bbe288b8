// `optiline diff A.png B.png`: the golden tests' pixel comparison as a command. Exit 0 within
// tolerance, 1 beyond it, 2 on bad input.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "render/image_diff.hpp"

namespace optiline::cli {
namespace {

struct DiffArgs {
  std::string actual, expected, output;
  int channel_tol = 0;
  double max_fraction = 0;
};

CommandRun configure(CLI::App& app) {
  auto args = std::make_shared<DiffArgs>();
  app.add_option("A", args->actual, "image to check (PNG)")->required();
  app.add_option("B", args->expected, "reference image (PNG)")->required();
  app.add_option("--channel-tol", args->channel_tol,
                 "largest per-channel difference (0-255) that still counts as equal")
      ->default_str("0")
      ->check(CLI::Range(0, 255));
  app.add_option("--max-fraction", args->max_fraction,
                 "largest fraction (0-1) of pixels allowed to differ")
      ->default_str("0")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("-o,--output", args->output, "write a diff image (faded A, differing pixels red)");
  return [args]() {
    const render::Image a = render::read_png(args->actual);
    const render::Image b = render::read_png(args->expected);
    const render::DiffTolerance tol{args->channel_tol, args->max_fraction};
    const render::DiffResult r = render::compare_images(a, b, tol);
    if (!args->output.empty()) core::write_file_atomic(args->output, render::encode_png(r.diff));
    std::printf("%s: %s\n", r.pass ? "within tolerance" : "DIFFERENT",
                render::describe(r, tol).c_str());
    return r.pass ? 0 : static_cast<int>(core::ExitCode::kNegative);
  };
}

const int reg = register_command(
    {"diff", "compare two PNG images with a per-channel tolerance", configure, 70});

}  // namespace
}  // namespace optiline::cli
