#pragma once
/** The HTML report: one self-contained file (CSS inline, plates as PNG data URIs) built from
 *  the embedded mustache templates, plus every plate as PNG and SVG under plates/. */
#include <filesystem>
#include <string>
#include <vector>

#include "report/report_input.hpp"
#include "templating/template_files.hpp"

namespace optiline::report {

/** How the report is written. */
struct ReportOptions {
  std::string title;         ///< empty: default_title(entries)
  std::string date;          ///< shown as "generated"; empty: no date (never the clock)
  std::string template_dir;  ///< read templates from here instead of the embedded ones
  bool progress = true;      ///< progress on stderr when it is a terminal
  unsigned threads = 0;      ///< plate render workers (0: the cores, at most 2); output bytes
                             ///< never depend on it
  bool pdf = false;          ///< also write DIR/report.pdf (pdf_report.hpp)
  bool timings = true;       ///< show recorded compute times (off: byte-identical reports of
                             ///< solves made on the fly, whose times vary run to run)
};

/** What writing the report did (timings are measured, and never written into the report). */
struct ReportStats {
  int plates = 0;              ///< plates rendered
  double render_ms = 0;        ///< wall time spent rendering plates (PNG + SVG), ms
  double render_cpu_ms = 0;    ///< CPU time of the process (all threads) while rendering, ms
  double total_ms = 0;         ///< wall time of write_report, ms
  std::filesystem::path html;  ///< the report file
  std::filesystem::path pdf;   ///< the PDF, when asked for
};

/** Renders every plate of `entries` and writes DIR/report.html and every plate as PNG and SVG in
 * DIR/plates. Throws core::OutputError (rendering, writing) or core::InputError (bad template dir).
 */
ReportStats write_report(const std::vector<ReportEntry>& entries, const std::filesystem::path& dir,
                         const ReportOptions& options);

/** What the report is about, for its title: "XC flight: PILOT, DATE, 56.22 points" or
 *  "Ski line: COURSE, 16.52 s", several joined; never just "optiline report". */
std::string default_title(const std::vector<ReportEntry>& entries);

/** One entry in words ("Ski line: COURSE, 16.52 s"), for titles and contents. */
std::string entry_title(const ReportEntry& entry);

/** The report date: `flag` when given, else SOURCE_DATE_EPOCH as "YYYY-MM-DD HH:MM UTC", else
 *  empty. Throws core::InputError for a SOURCE_DATE_EPOCH that is not a non-negative integer. */
std::string report_date(const std::string& flag);

/** Standard base64 (RFC 4648) of bytes, for data URIs. */
std::string base64(const std::string& bytes);

using templating::load_template;  // templating/template_files.hpp: the report's templates

}  // namespace optiline::report
