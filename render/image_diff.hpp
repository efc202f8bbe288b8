#pragma once
/** Pixel comparison of two images, shared by `optiline diff` and the golden-image tests:
 *  decoded RGBA compared channel by channel with a tolerance, and a maximum fraction of pixels
 *  allowed to differ beyond it (Mapnik / VTK style). */
#include <cstdint>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace optiline::render {

/** Decodes PNG bytes. Throws core::InputError(`name`, reason) when they are not a PNG. */
Image decode_png(const std::string& png_bytes, const std::string& name);

/** Reads and decodes a PNG file. Throws core::InputError. */
Image read_png(const std::string& path);

/** Rasterises SVG bytes with librsvg at `width` x `height` px (0: the SVG's own size), on
 *  white. Throws core::InputError(`name`, reason) when they are not a readable SVG. */
Image rasterise_svg(const std::string& svg_bytes, const std::string& name, int width = 0,
                    int height = 0);

/** Mean structural similarity (SSIM, Wang et al. 2004) of the two images' luma over 8x8 windows
 *  (step 4), 1 for identical images; 0 when the sizes differ. */
double ssim(const Image& a, const Image& b);

/** Encodes an image as PNG bytes. Throws core::OutputError. */
std::string encode_png(const Image& image);

/** How close two images must be: the pixel count (at most max_fraction of the pixels beyond
 *  channel_tol) when check_pixels, and the SSIM when min_ssim > 0; each checked criterion must
 *  hold. With min_ssim > 0 and check_pixels false the SSIM alone decides. */
struct DiffTolerance {
  int channel_tol = 0;        ///< largest per-channel difference that still counts as equal
  double max_fraction = 0.0;  ///< largest fraction of differing pixels that still passes
  double min_ssim = 0.0;      ///< smallest SSIM that still passes (0: not checked)
  bool check_pixels = true;   ///< false: the differing-pixel count is measured, not checked
  /** Whether the pixel count decides: always without an SSIM bar (else nothing would be). */
  bool pixels_checked() const { return check_pixels || !(min_ssim > 0); }
};

/** What the comparison measured. */
struct DiffResult {
  bool same_size = false;
  int width = 0, height = 0;                    ///< the actual image's size, px
  int expected_width = 0, expected_height = 0;  ///< the reference's size, px
  std::int64_t pixels = 0;                      ///< pixels compared
  std::int64_t differing = 0;                   ///< pixels with some channel beyond channel_tol
  int max_channel_delta = 0;                    ///< largest per-channel difference seen (0-255)
  double fraction = 0;                          ///< differing / pixels
  double ssim = -1;                             ///< mean SSIM when min_ssim was asked for, else -1
  bool pass = false;  ///< same size and every checked criterion of the DiffTolerance holds
  Image diff;         ///< visualisation: faded actual, differing pixels in red
};

/** Compares `actual` against `expected`. */
DiffResult compare_images(const Image& actual, const Image& expected, const DiffTolerance& tol);

/** One line of figures: "size WxH, differing N of M pixels (F%, allowed A%) beyond channel
 *  tolerance T, max channel delta D[, SSIM S (at least S0)]", or both sizes when they differ. */
std::string describe(const DiffResult& r, const DiffTolerance& tol);

}  // namespace optiline::render
