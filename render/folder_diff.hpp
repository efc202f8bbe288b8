#pragma once
/** Comparison of two sets of plates (two report folders, two plates/ folders, or any folders of
 *  PNG and SVG images), for users who keep reference plates in their own tests: plates matched
 *  by file name; PNG compared by decoded pixels; SVG rasterised with librsvg, both at the
 *  reference's size, then compared the same way; plates missing from either side listed. With
 *  a gallery folder, an HTML page shows actual, reference and difference of every plate that
 *  differs (VTK's and Mapnik's visual-test galleries). */
#include <filesystem>
#include <string>
#include <vector>

#include "render/image_diff.hpp"

namespace optiline::render {

/** One plate present on both sides. */
struct PlateDiff {
  std::string name;  ///< file name, e.g. "2-xc-map.svg"
  DiffResult result;
};

/** What comparing two plate sets found. */
struct PlateSetDiff {
  std::vector<PlateDiff> compared;   ///< every plate on both sides, by name
  std::vector<std::string> missing;  ///< in the reference only
  std::vector<std::string> extra;    ///< in the checked set only
  /** True when every compared plate passes and none is missing or extra. */
  bool pass() const;
};

/** The folder whose plates a path names: DIR/plates for a report folder (or the folder of a
 *  report.html), else DIR itself. Throws core::InputError when it is not a folder. */
std::filesystem::path plate_folder(const std::filesystem::path& path);

/** Compares the *.png and *.svg plates of `actual` against `expected` (plate_folder of each).
 *  When `gallery` is not empty, writes gallery/index.html and the images it shows. Throws
 *  core::InputError for unreadable folders or images and when either side holds no plate
 *  ("no plates found in DIR": nothing compared never passes), core::OutputError for the
 *  gallery. */
PlateSetDiff compare_plate_folders(const std::filesystem::path& actual,
                                   const std::filesystem::path& expected, const DiffTolerance& tol,
                                   const std::filesystem::path& gallery = {});

}  // namespace optiline::render
