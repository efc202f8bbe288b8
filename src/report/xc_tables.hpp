#pragma once
/** The report's tables of a scored flight: turnpoints with their IGC lines, legs, and the
 *  verification boxes (each solution's arithmetic, a claim's checks). Built once as text, for
 *  the HTML section and the PDF alike. */
#include <optional>
#include <string>
#include <vector>

#include "model/xc_arithmetic.hpp"
#include "model/xc_score.hpp"
#include "report/text_table.hpp"

namespace optiline::report {

/** A position as "46.12345° N 8.12345° E". */
std::string latlon_text(double lat, double lon);

/** What a solution status means, for the report's status key. */
const char* xc_status_meaning(model::XcStatus status);

/** Every status that appears among the solutions, with its meaning (in order of appearance). */
TextTable xc_status_key_table(const model::XcScore& s);

/** One verification box: what is verified, its formula and status, and each step. */
struct VerifyBox {
  std::string title, formula, status;
  bool open = false;  ///< shown unfolded on screen (the best solution, a claim)
  std::vector<model::XcVerifyStep> steps;
};

/** Every found solution's box (the best one open), then the claim's when there is one. */
std::vector<VerifyBox> xc_verification_boxes(const model::XcScore& s);

/** Cells of one point row: label, position, alt (m), UTC, local time ("" without a time zone),
 *  fix, IGC line. */
std::vector<std::string> xc_point_cells(const std::string& label, const model::XcPoint& p,
                                        const std::optional<int>& utc_offset_min);

/** The best solution's points in flight order (start, closing start, turnpoints, closing end,
 *  finish) as `xc_point_cells` rows; the local column only where the flight has a time zone. */
TextTable xc_points_table(const model::XcScore& s);

/** The best solution's legs: number, length (km), share (%). */
TextTable xc_legs_table(const model::XcSolution& b);

/** "2.31 km of 3.00 km allowed", or "" where the solution has no closing rule. */
std::string xc_closing_text(const model::XcSolution& b);

/** The airspace check in one sentence: how many airspaces of which files, how many violated
 *  and skipped ("" without a check). */
std::string xc_airspace_text(const model::XcScore& s);

/** The violated airspaces: name, class, floor - ceiling, entered, left, entries, fixes inside,
 *  deepest incursion (m). */
TextTable xc_airspace_table(const model::XcScore& s);

/** The airspaces the check could not judge: name, reason. */
TextTable xc_airspace_skipped_table(const model::XcScore& s);

/** The ground check in one sentence: the rasters, take-off and landing against the ground, the
 *  lowest height above it and the fixes without a ground height; or what was skipped without a
 *  terrain ("" without a check). */
std::string xc_terrain_text(const model::XcScore& s);

/** "12 m above the ground (1510 m)" for a take-off or landing, or that the ground is unknown. */
std::string xc_ground_at_text(const model::XcGroundAt& g);

}  // namespace optiline::report
