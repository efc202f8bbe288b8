#pragma once
/** The printable report: one PDF through Cairo's PDF surface, for coaches and officials who
 *  print or mail a report. A4 landscape; first each result's facts and tables as the HTML has
 *  them (the same cells: gate splits, the runs' ranking, gate and sector tables; a flight's
 *  types, status key, legs, closing gap, turnpoints and verification boxes), then every plate
 *  on its own page, drawn as vectors by the plate's own draw function (3-D plates as their
 *  image). Text wraps, never cut short; each page's footer names its sources and says "page N
 *  of M". Deterministic bytes: the PDF dates come from `date_iso` (never the clock). */
#include <string>
#include <vector>

#include "render/plate.hpp"
#include "report/report_input.hpp"

namespace optiline::report {

/** One plate of the PDF with the entry it belongs to. */
struct PdfPlate {
  const render::Plate* plate = nullptr;
  std::size_t entry = 0;
};

/** Renders the PDF into bytes. `date_iso` ("YYYY-MM-DDThh:mm:ss", may be empty: the epoch) is
 *  written as the creation and modification date. Throws core::OutputError. */
std::string render_pdf(const std::vector<ReportEntry>& entries, const std::vector<PdfPlate>& plates,
                       const std::string& title, const std::string& provenance,
                       const std::string& date_iso);

/** SOURCE_DATE_EPOCH as "YYYY-MM-DDThh:mm:ss" (UTC), else "1970-01-01T00:00:00". */
std::string pdf_date();

}  // namespace optiline::report
