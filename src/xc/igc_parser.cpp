/** Lenient IGC parser. Record layout from the FAI IGC technical specification (Appendix A to the
 *  Sporting Code, Section 7, "Technical Specification for IGC-approved GNSS flight recorders"):
 *  B records carry HHMMSS, DDMMmmm[NS], DDDMMmmm[EW], fix validity A/V, 5-char pressure and GNSS
 *  altitudes, then the extensions the I record declares by 1-based byte ranges. Everything the
 *  parser drops or repairs becomes a diagnostic with its line number
 *  (src/xc/README.md §IGC input). */
#include "xc/igc_parser.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <type_traits>

#include "core/errors.hpp"
#include "core/file_text.hpp"
#include "geo/earth.hpp"

namespace optiline::xc {
namespace {

using model::XcSeverity::kInfo;
constexpr auto kWarning = model::XcSeverity::kWarning;
constexpr std::int64_t kDayS = 86400;

/** Collects diagnostics, listing the first kMaxDiagnosticsPerKind of each kind and counting the
 *  rest, so a file with 50 000 duplicate fixes does not produce a 5 MB report. */
class DiagnosticSink {
 public:
  /** `message` is a string or a callable returning one; a callable is only called for listed
   *  lines, which keeps files with tens of thousands of dropped fixes fast. */
  template <class Message>
  void add(std::string_view kind, std::int64_t line, model::XcSeverity severity,
           Message&& message) {
    // A file with tens of thousands of dropped fixes adds the same kind over and over, from the
    // same string literal: the last kind's entry is kept (map iterators stay valid).
    if (kind.data() != last_kind_.data() || kind.size() != last_kind_.size()) {
      auto it = kinds_.find(kind);
      if (it == kinds_.end()) it = kinds_.emplace(std::string(kind), Kind{}).first;
      last_kind_ = kind;
      last_ = &it->second;
    }
    Kind& k = *last_;
    if (k.count == 0) k.first_line = line;
    ++k.count;
    if (k.count <= kMaxDiagnosticsPerKind) {
      if constexpr (std::is_invocable_v<Message>) {
        out_.push_back({line, severity, message()});
      } else {
        out_.push_back({line, severity, std::string(std::forward<Message>(message))});
      }
    } else {
      if (k.first_hidden == 0) {
        k.first_hidden = line;
        k.severity = severity;
      }
      k.last_hidden = line;
    }
  }

  /** Every kind recorded so far with its count and first line, e.g. "799 x duplicate time (first
   *  on line 7)", joined by "; " ("none" when empty): the reasons an error points to. */
  std::string kinds_text() const {
    std::string t;
    for (const auto& [name, k] : kinds_) {
      t += (t.empty() ? "" : "; ") + std::to_string(k.count) + " x " + name + " (first on line " +
           std::to_string(k.first_line) + ")";
    }
    return t.empty() ? "none" : t;
  }

  std::vector<model::XcDiagnostic> finish() {
    for (const auto& [name, k] : kinds_) {
      if (k.count <= kMaxDiagnosticsPerKind) continue;
      out_.push_back({k.first_hidden, k.severity,
                      std::to_string(k.count - kMaxDiagnosticsPerKind) + " more \"" + name +
                          "\" lines like the above, not listed (lines " +
                          std::to_string(k.first_hidden) + "-" + std::to_string(k.last_hidden) +
                          ")"});
    }
    merge_in_line_order(out_, {});
    return std::move(out_);
  }

 private:
  struct Kind {
    std::size_t count = 0;
    std::int64_t first_line = 0, first_hidden = 0, last_hidden = 0;
    model::XcSeverity severity = kInfo;
  };
  std::map<std::string, Kind, std::less<>> kinds_;  // ordered: deterministic summary order
  std::string_view last_kind_;  // the kind of the last add (its caller's string) and its entry
  Kind* last_ = nullptr;
  std::vector<model::XcDiagnostic> out_;
};

/** The B-record extensions the parser reads (the others are skipped). */
enum class ExtensionKind { kOther, kLad, kLod, kFxa, kSiu, kEnl };

struct Extension {
  std::size_t start = 0, finish = 0;  // 1-based inclusive byte range in the B record
  std::string code;
  ExtensionKind kind = ExtensionKind::kOther;  // from code, once per I record, not per fix
  double scale = 1;  // LAD/LOD: 10^(3 + digits), the divisor of the extra minute digits
};

// Called several times per B record: a plain loop the compiler inlines.
inline bool all_digits(std::string_view s) noexcept {
  if (s.empty()) return false;
  for (const char c : s) {
    if (static_cast<unsigned char>(c - '0') > 9) return false;
  }
  return true;
}

int to_int(std::string_view s) {
  int v = 0;
  for (char c : s) v = v * 10 + (c - '0');
  return v;
}

std::string_view trim_field(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\0'))
    s.remove_suffix(1);
  return s;
}

/** Header text made safe for JSON/XML: UTF-8 (Windows-1252 decoded when not), control characters
 *  replaced by spaces. Sets `repaired` when it had to decode. */
std::string clean_text(std::string_view raw, bool& repaired) {
  std::string s =
      is_valid_utf8(raw) ? std::string(raw) : (repaired = true, windows1252_to_utf8(raw));
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return std::string(trim_field(s));
}

/** Raw file text for a message: printable ASCII kept, other bytes as \xNN (messages must be
 *  valid UTF-8 whatever the file holds), at most 40 characters. */
std::string escaped_bytes(std::string_view raw) {
  std::string out;
  for (char c : raw.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      out += buf;
    }
  }
  if (raw.size() > 40) out += "...";
  return out;
}

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", u);
  return buf;
}

/** A B record that passed the format checks, before time and spike filtering. */
struct Candidate {
  Fix fix;
  std::int64_t raw_s = 0;  // time of day as written, s
  std::int64_t seq = 0;    // how many B records reached sequencing before it (runs of it)
};

double distance_m(const Fix& a, const Fix& b) {
  return geo::sphere_distance_km({a.lat_deg, a.lon_deg}, {b.lat_deg, b.lon_deg}) * 1000.0;
}

bool reachable(const Fix& a, const Fix& b) {
  const double dt = static_cast<double>(std::llabs(b.t_s - a.t_s));
  const double limit_m = kSpikeSlackM + kSpikeSpeedMps * dt;
  // Most steps are a few metres, far inside the limit: the great circle is no longer than the
  // path along the meridian and then the parallel, R (|dlat| + |dlon|) (radians), so below the
  // limit with room for the haversine's rounding (1e-9 relative, a micrometre) the answer is
  // yes without its seven trigonometric calls; otherwise it is measured as before.
  constexpr double kMPerDeg = geo::kFaiEarthRadiusKm * 1000.0 * 3.14159265358979323846 / 180.0;
  const double path_m =
      kMPerDeg * (std::fabs(b.lat_deg - a.lat_deg) + std::fabs(b.lon_deg - a.lon_deg));
  if (path_m * (1 + 1e-9) + 1e-6 <= limit_m) return true;
  return distance_m(a, b) <= limit_m;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  IgcFile run() {
    if (text_.size() > kMaxIgcBytes) {
      throw core::InputError(path_, "file is " + std::to_string(text_.size()) +
                                        " bytes, more than the IGC limit of " +
                                        std::to_string(kMaxIgcBytes) + " bytes");
    }
    if (text_.size() >= 3 && text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    sniff();
    igc_.path = path_;
    // A B record is 35 bytes or more: this bound avoids regrowing the fix arrays.
    cands_.reserve(std::min(kMaxIgcFixes, text_.size() / 35 + 1));
    split_lines();
    if (igc_.b_records == 0) {
      if (!saw_igc_record_) {
        throw core::InputError(core::where(path_, 1),
                               "not an IGC file: no A, H or B records (an IGC file starts with an "
                               "A record and holds B-record fixes)");
      }
      throw core::InputError(core::where(path_, line_no_),
                             "no B records: the file holds no fixes to score");
    }
    if (igc_.b_records > 1 && same_b_records_ == igc_.b_records) {
      throw core::InputError(core::where(path_, first_b_line_),
                             "every B record is identical: " + std::to_string(igc_.b_records) +
                                 " copies of line " + std::to_string(first_b_line_) +
                                 " (one fix repeated, no track to score)");
    }
    order_segments();
    remove_spikes();
    if (igc_.fixes.size() < kMinUsableFixes) {
      throw core::InputError(core::where(path_, last_b_line_),
                             "only " + std::to_string(igc_.fixes.size()) + " usable fixes out of " +
                                 std::to_string(igc_.b_records) + " B records (at least " +
                                 std::to_string(kMinUsableFixes) +
                                 " are needed); the dropped-line reasons: " + sink_.kinds_text());
    }
    mark_altitude_outliers(&Fix::gnss_alt_m, &Fix::gnss_alt_outlier, "GNSS");
    mark_altitude_outliers(&Fix::pressure_alt_m, &Fix::pressure_alt_outlier, "pressure");
    finish_header();
    if (igc_.date.empty()) {
      sink_.add("missing date", 0, kWarning,
                "no HFDTE date record: times are UTC times of day only, so GeoJSON coordTimes, "
                "KML times and GPX times are left out and the score shows times without a date");
    }
    igc_.has_pressure_alt = std::any_of(igc_.fixes.begin(), igc_.fixes.end(),
                                        [](const Fix& f) { return f.pressure_alt_m != 0; });
    igc_.has_gnss_alt = std::any_of(igc_.fixes.begin(), igc_.fixes.end(),
                                    [](const Fix& f) { return f.gnss_alt_m != 0; });
    igc_.g_record = g_present_ ? "present, not verified" : "absent";
    igc_.diagnostics = sink_.finish();
    return std::move(igc_);
  }

 private:
  void sniff() {
    const std::string_view head = text_.substr(0, 65536);
    if (const auto nul = head.find('\0'); nul != std::string_view::npos) {
      const auto line = 1 + std::count(head.begin(), head.begin() + static_cast<long>(nul), '\n');
      throw core::InputError(
          core::where(path_, static_cast<std::size_t>(line)),
          "not an IGC file: binary data (a NUL byte at offset " + std::to_string(nul) + ")");
    }
    const auto first = head.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) {
      throw core::InputError(core::where(path_, 1), "not an IGC file: the file is empty");
    }
    const auto line = 1 + std::count(head.begin(), head.begin() + static_cast<long>(first), '\n');
    const char c = head[first];
    const auto at = core::where(path_, static_cast<std::size_t>(line));
    if (c == '{' || c == '[') throw core::InputError(at, "not an IGC file: it looks like JSON");
    if (c == '<') {
      throw core::InputError(at, "not an IGC file: it looks like XML (GPX and KML are not read)");
    }
  }

  void split_lines() {
    std::size_t pos = 0;
    const std::size_t n = text_.size();
    const char* const base = text_.data();
    while (pos < n) {
      // The line's end: the first LF, or a CR before it (memchr scans a word at a time).
      const void* lf = std::memchr(base + pos, '\n', n - pos);
      std::size_t end = lf ? static_cast<std::size_t>(static_cast<const char*>(lf) - base) : n;
      if (const void* cr = std::memchr(base + pos, '\r', end - pos)) {
        end = static_cast<std::size_t>(static_cast<const char*>(cr) - base);
      }
      ++line_no_;
      line(text_.substr(pos, end - pos));
      // CRLF is one break; a lone CR (old Mac) or LF is one break too.
      if (end < n && text_[end] == '\r' && end + 1 < n && text_[end + 1] == '\n') ++end;
      pos = end + 1;
    }
  }

  void line(std::string_view raw) {
    if (raw.size() > kMaxIgcLineBytes) {
      if (raw.front() == 'B') ++igc_.b_records;  // a B record still, if a corrupt one
      sink_.add(
          "over-long line", line_no_, kWarning,
          "line of " + std::to_string(raw.size()) + " bytes (IGC lines are at most 76): skipped");
      return;
    }
    // Most lines have nothing to trim: then trim_field would return them as they are.
    const bool clean = !raw.empty() && raw.front() != ' ' && raw.front() != '\t' &&
                       raw.back() != ' ' && raw.back() != '\t' && raw.back() != '\0';
    const std::string_view s = clean ? raw : trim_field(raw);
    if (s.empty()) return;
    switch (s[0]) {
      case 'A':
        saw_igc_record_ = true;
        if (igc_.logger.empty()) {
          bool repaired = false;
          igc_.logger = clean_text(s.substr(1), repaired);
        }
        break;
      case 'H':
        saw_igc_record_ = true;
        header(s);
        break;
      case 'I':
        extensions(s);
        break;
      case 'B':
        saw_igc_record_ = true;
        ++igc_.b_records;
        last_b_line_ = line_no_;
        count_same_b_record(s);
        b_record(s);
        break;
      case 'G':
        g_present_ = true;
        break;
      case 'C':  // task declaration
      case 'D':  // differential GNSS
      case 'E':  // events
      case 'F':  // satellite constellation
      case 'J':  // K-record extensions
      case 'K':  // low-rate data
      case 'L':  // comments
        break;
      default:
        sink_.add("unknown record", line_no_, kInfo,
                  "unknown record type " + printable(s[0]) + ": line skipped");
    }
  }

  /** Counts B records equal to the first one (a logger stuck on one fix repeats it verbatim). */
  void count_same_b_record(std::string_view s) {
    if (first_b_line_ == 0) {
      first_b_line_ = line_no_;
      first_b_ = s;
    }
    // The seconds digit (byte 6) differs between almost any two records: checked first, it
    // spares the full comparison.
    same_b_records_ +=
        s.size() == first_b_.size() && (s.size() < 7 || s[6] == first_b_[6]) && s == first_b_;
  }

  void header(std::string_view s) {
    if (s.size() < 5) return;
    // H + source (F recorder, O observer, P pilot, or an odd one) + 3-letter subject.
    const std::string_view subject = s.substr(2, 3);
    std::string_view value = s.substr(5);
    auto after_colon = [&](std::string_view v) {
      const auto colon = v.find(':');
      return colon == std::string_view::npos ? v : v.substr(colon + 1);
    };
    auto text = [&](std::string_view v) {
      bool repaired = false;
      std::string out = clean_text(v, repaired);
      if (repaired) {
        sink_.add("header encoding", line_no_, kInfo,
                  "H" + escaped_bytes(subject) + " text is not UTF-8: decoded as Windows-1252 (\"" +
                      out + "\")");
      }
      return out;
    };
    if (subject == "DTE") {
      date_line(value);
    } else if (subject == "PLT") {
      if (igc_.pilot.empty()) igc_.pilot = text(after_colon(value));
    } else if (subject == "GTY") {
      if (glider_type_.empty()) glider_type_ = text(after_colon(value));
    } else if (subject == "GID") {
      if (glider_id_.empty()) glider_id_ = text(after_colon(value));
    } else if (subject == "TZN") {
      time_zone(after_colon(value));
    } else if (subject == "SIT") {  // HFSITSITE:name (Flytec, XCTrack)
      if (igc_.site.empty()) igc_.site = text(after_colon(value));
    } else if (subject == "CID") {
      if (igc_.competition_id.empty()) igc_.competition_id = text(after_colon(value));
    }
  }

  void date_line(std::string_view value) {
    if (!igc_.date.empty()) return;
    // Both HFDTEddmmyy (before 2015) and HFDTEDATE:ddmmyy,nn (current spec).
    std::string_view v = trim_field(value);
    if (v.substr(0, 4) == "DATE") v.remove_prefix(4);
    while (!v.empty() && (v.front() == ':' || v.front() == ' ')) v.remove_prefix(1);
    if (v.size() < 6 || !all_digits(v.substr(0, 6))) {
      sink_.add("bad date", line_no_, kWarning,
                "date header \"" + escaped_bytes(value) + "\" is not ddmmyy: ignored");
      return;
    }
    const int dd = to_int(v.substr(0, 2)), mm = to_int(v.substr(2, 2)), yy = to_int(v.substr(4, 2));
    static constexpr std::array<int, 12> kDays{31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (mm < 1 || mm > 12 || dd < 1 || dd > kDays[static_cast<std::size_t>(mm - 1)]) {
      sink_.add("bad date", line_no_, kWarning,
                "date header \"" + escaped_bytes(value) + "\" is not a calendar date: ignored");
      return;
    }
    // IGC dates have two-digit years; the format dates from 1995, so 80-99 are 19xx.
    const int year = yy >= 80 ? 1900 + yy : 2000 + yy;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", year, mm, dd);
    igc_.date = buf;
    v.remove_prefix(6);
    if (!v.empty() && v.front() == ',') {
      const std::string_view nn = trim_field(v.substr(1));
      if (all_digits(nn) && nn.size() <= 3) igc_.flight_of_day = to_int(nn);
    }
  }

  /** HFTZNTIMEZONE:+2, :2.00, :-3.5, :5:30, Flytec's HFTZNUTCOFFSET:  8.00h: hours east of UTC
   *  (decimal or hh:mm, an optional trailing h), at most 14. */
  void time_zone(std::string_view value) {
    if (igc_.utc_offset_min) return;
    std::string_view v = trim_field(value);
    if (!v.empty() && (v.back() == 'h' || v.back() == 'H'))
      v = trim_field(v.substr(0, v.size() - 1));
    int sign = 1;
    if (!v.empty() && (v.front() == '+' || v.front() == '-')) {
      sign = v.front() == '-' ? -1 : 1;
      v.remove_prefix(1);
    }
    const auto sep = v.find_first_of(".:");
    const std::string_view hours = v.substr(0, sep);
    const std::string_view rest = sep == std::string_view::npos ? "" : v.substr(sep + 1);
    bool ok = all_digits(hours) && hours.size() <= 2 &&
              (sep == std::string_view::npos || (all_digits(rest) && rest.size() <= 2));
    int minutes = ok ? to_int(hours) * 60 : 0;
    if (ok && sep != std::string_view::npos) {
      if (v[sep] == ':') {  // hh:mm
        ok = to_int(rest) < 60;
        minutes += to_int(rest);
      } else {  // decimal hours, "5.5" or "5.50"
        minutes += to_int(rest) * 60 / (rest.size() == 1 ? 10 : 100);
      }
    }
    ok = ok && minutes <= 14 * 60;
    if (!ok) {
      sink_.add("bad time zone", line_no_, kWarning,
                "time zone header \"" + escaped_bytes(value) +
                    "\" is not hours from UTC (e.g. +2, 2.00, -3.5, 5:30, at most 14): ignored");
      return;
    }
    igc_.utc_offset_min = sign * minutes;
  }

  void extensions(std::string_view s) {
    // I NN then NN times SS FF CCC (1-based start and finish byte, 3-letter code).
    exts_.clear();
    if (s.size() < 3 || !all_digits(s.substr(1, 2))) {
      sink_.add("bad I record", line_no_, kWarning,
                "malformed I record: B-record extensions ignored");
      return;
    }
    const int count = to_int(s.substr(1, 2));
    if (s.size() < 3 + static_cast<std::size_t>(count) * 7) {
      sink_.add("bad I record", line_no_, kWarning,
                "I record declares " + std::to_string(count) +
                    " extensions but is too short: B-record extensions ignored");
      return;
    }
    for (int k = 0; k < count; ++k) {
      const std::string_view e = s.substr(3 + static_cast<std::size_t>(k) * 7, 7);
      if (!all_digits(e.substr(0, 4))) {
        sink_.add("bad I record", line_no_, kWarning,
                  "I record entry \"" + escaped_bytes(e) + "\" is malformed: ignored");
        continue;
      }
      Extension x{static_cast<std::size_t>(to_int(e.substr(0, 2))),
                  static_cast<std::size_t>(to_int(e.substr(2, 2))), std::string(e.substr(4, 3))};
      if (x.code == "LAD" || x.code == "LOD") {
        x.kind = x.code == "LAD" ? ExtensionKind::kLad : ExtensionKind::kLod;
        x.scale = std::pow(10.0, 3.0 + static_cast<double>(x.finish - x.start + 1));
      } else if (x.code == "FXA") {
        x.kind = ExtensionKind::kFxa;
      } else if (x.code == "SIU") {
        x.kind = ExtensionKind::kSiu;
      } else if (x.code == "ENL") {
        x.kind = ExtensionKind::kEnl;
      }
      if (x.start < 36 || x.finish < x.start) {
        sink_.add("bad I record", line_no_, kWarning,
                  "I record extension " + escaped_bytes(x.code) + " at bytes " +
                      std::to_string(x.start) + "-" + std::to_string(x.finish) +
                      " overlaps the fixed B-record fields: ignored");
        continue;
      }
      exts_.push_back(std::move(x));
    }
  }

  void malformed(const std::string& why) {
    sink_.add("malformed B record", line_no_, kWarning,
              "malformed B record (" + why + "): skipped");
  }

  void b_record(std::string_view s) {
    if (s.size() < 35) {
      malformed(std::to_string(s.size()) + " characters, at least 35 needed");
      return;
    }
    // The fixed columns by offset (the file's hottest loop: one B record a second of flight);
    // the checks and their order are those of the field-by-field reading they replace.
    const char* const c = s.data();
    const auto digits = [c](std::size_t at, std::size_t len) {
      for (std::size_t k = at; k < at + len; ++k) {
        if (static_cast<unsigned char>(c[k] - '0') > 9) return false;
      }
      return true;
    };
    const auto number = [c](std::size_t at, std::size_t len) {
      int v = 0;
      for (std::size_t k = at; k < at + len; ++k) v = v * 10 + (c[k] - '0');
      return v;
    };
    // A 5-character IGC altitude at `at`: digits, or '-' then digits (e.g. "-0123").
    const auto altitude = [&](std::size_t at) -> std::optional<int> {
      if (c[at] == '-') {
        if (!digits(at + 1, 4)) return std::nullopt;
        return -number(at + 1, 4);
      }
      if (!digits(at, 5)) return std::nullopt;
      return number(at, 5);
    };
    if (!digits(1, 6)) return malformed("time is not HHMMSS");
    const int hh = number(1, 2), mi = number(3, 2), ss = number(5, 2);
    if (hh > 23 || mi > 59 || ss > 59) {
      return malformed("time " + std::string(s.substr(1, 6)) + " out of range");
    }
    if (!digits(7, 7) || (s[14] != 'N' && s[14] != 'S')) {
      return malformed("latitude is not DDMMmmm[NS]");
    }
    if (!digits(15, 8) || (s[23] != 'E' && s[23] != 'W')) {
      return malformed("longitude is not DDDMMmmm[EW]");
    }
    const char validity = s[24];
    if (validity != 'A' && validity != 'V') return malformed("fix validity is not A or V");
    const auto p_alt = altitude(25);
    const auto g_alt = altitude(30);
    if (!p_alt) return malformed("pressure altitude is not 5 digits");
    if (!g_alt) return malformed("GNSS altitude is not 5 digits");

    double lat_min = number(9, 5) / 1000.0;
    double lon_min = number(18, 5) / 1000.0;
    Fix f;
    f.igc_line = line_no_;
    f.pressure_alt_m = *p_alt;
    f.gnss_alt_m = *g_alt;
    for (const Extension& x : exts_) {
      if (x.kind == ExtensionKind::kOther) continue;
      if (x.finish > s.size()) continue;  // shorter B record: this extension was not written
      const std::string_view v(s.data() + x.start - 1, x.finish - x.start + 1);  // within s
      if (!all_digits(v) || v.size() > 9) continue;  // 9 digits fit an int
      switch (x.kind) {
        case ExtensionKind::kLad:
          lat_min += to_int(v) / x.scale;
          break;
        case ExtensionKind::kLod:
          lon_min += to_int(v) / x.scale;
          break;
        case ExtensionKind::kFxa:
          f.fxa_m = to_int(v);
          break;
        case ExtensionKind::kSiu:
          f.siu = to_int(v);
          break;
        case ExtensionKind::kEnl:
          f.enl = to_int(v);
          break;
        case ExtensionKind::kOther:
          break;
      }
    }
    const int lat_deg = number(7, 2), lon_deg = number(15, 3);
    if (lat_min >= 60.0 || lon_min >= 60.0) return malformed("minutes of arc of 60 or more");
    f.lat_deg = (lat_deg + lat_min / 60.0) * (s[14] == 'S' ? -1 : 1);
    f.lon_deg = (lon_deg + lon_min / 60.0) * (s[23] == 'W' ? -1 : 1);
    if (std::abs(f.lat_deg) > 90.0 || std::abs(f.lon_deg) > 180.0) {
      return malformed("position outside -90..90, -180..180");
    }
    if (validity == 'V') {
      sink_.add("V fix", line_no_, kInfo, "fix marked V (no 3-D GNSS fix): dropped");
      return;
    }
    if (f.lat_deg == 0.0 && f.lon_deg == 0.0) {
      sink_.add("0/0 fix", line_no_, kInfo, "position 0/0 (no GNSS position yet): dropped");
      return;
    }
    sequence(f, hh * 3600 + mi * 60 + ss);
  }

  /** Places a fix in time: keeps the first of equal times, accepts a midnight rollover only when
   *  it is plausible, and drops any other backward step. */
  void sequence(Fix f, std::int64_t raw_s) {
    ++sequenced_;
    for (;;) {
      f.t_s = day_ * kDayS + raw_s;
      if (cands_.empty() || f.t_s > cands_.back().fix.t_s) break;
      const Candidate& last = cands_.back();
      if (f.t_s == last.fix.t_s) {
        sink_.add("duplicate time", line_no_, kInfo, [&] {
          return "duplicate time " + hms(raw_s) + ": fix dropped (the first one, line " +
                 std::to_string(last.fix.igc_line) + ", is kept)";
        });
        return;
      }
      // Backward. A midnight rollover: the previous fix late in the evening, this one early in the
      // morning, the gap under an hour and the position continuous.
      const std::int64_t gap_s = raw_s + kDayS - last.raw_s;
      if (last.raw_s >= 22 * 3600 && raw_s < 2 * 3600 && gap_s <= 3600) {
        Fix next = f;
        next.t_s = (day_ + 1) * kDayS + raw_s;
        if (reachable(last.fix, next)) {
          ++day_;
          sink_.add("midnight rollover", line_no_, kInfo,
                    "midnight rollover (" + hms(last.raw_s) + " then " + hms(raw_s) +
                        "): this and later fixes are on the next UTC day");
          continue;
        }
      }
      // A single fix whose time leapt ahead makes every later fix look backward: drop it instead.
      if (cands_.size() >= 2) {
        const Candidate& before = cands_[cands_.size() - 2];
        if (last.fix.t_s - before.fix.t_s > 300 && f.t_s > before.fix.t_s) {
          sink_.add("time jumps ahead", last.fix.igc_line, kWarning,
                    "time " + hms(last.raw_s) + " leaps " +
                        std::to_string(last.fix.t_s - before.fix.t_s) +
                        " s ahead and the next fix goes back: this fix dropped");
          day_ = before.fix.t_s / kDayS;
          cands_.pop_back();
          continue;
        }
      }
      backward_.push_back({{f, raw_s, sequenced_}, last.fix.igc_line, last.raw_s});
      return;
    }
    if (cands_.size() >= kMaxIgcFixes) {
      throw core::InputError(core::where(path_, line_no_),
                             "more than " + std::to_string(kMaxIgcFixes) +
                                 " usable fixes: refused (thin the track first)");
    }
    cands_.push_back({f, raw_s});
  }

  /** The fixes that went back in time (kept aside by sequence). A run of at least
   *  kMinUsableFixes of them, one after the other in the file and in time, is a segment of a
   *  file written out of order (concatenated logs, swapped halves): all fixes are then ordered
   *  by time and exact duplicates dropped, provided each segment keeps to its own time span;
   *  segments that interleave, or two different fixes at one time, refuse the file. Shorter runs
   *  are glitches: dropped, each with its warning. */
  void order_segments() {
    if (backward_.empty()) return;
    std::vector<Candidate> moved;
    std::vector<std::pair<std::int64_t, std::int64_t>> moved_lines;
    std::size_t segments = 1;
    for (std::size_t a = 0; a < backward_.size();) {
      std::size_t b = a + 1;
      while (b < backward_.size() && backward_[b].c.seq == backward_[b - 1].c.seq + 1 &&
             backward_[b].c.fix.t_s > backward_[b - 1].c.fix.t_s) {
        ++b;
      }
      const Backward& first = backward_[a];
      const std::int64_t to_line = backward_[b - 1].c.fix.igc_line;
      const bool segment = b - a >= kMinUsableFixes;
      sink_.add("time goes backward", first.c.fix.igc_line, kWarning, [&] {
        return "time " + hms(first.c.raw_s) + " is before the previous fix's " +
               hms(first.prev_raw_s) + " (line " + std::to_string(first.prev_line) + "): " +
               (b - a == 1
                    ? std::string("this fix is")
                    : "lines " + std::to_string(first.c.fix.igc_line) + "-" +
                          std::to_string(to_line) + " (" + std::to_string(b - a) + " fixes) are") +
               " out of time order" +
               (segment ? ", a segment of the track written out of order"
                        : ", too few to be a segment of the track (" +
                              std::to_string(kMinUsableFixes) + " or more): dropped");
      });
      if (segment) {
        for (std::size_t k = a; k < b; ++k) {
          moved.push_back(backward_[k].c);
          moved.back().seq = static_cast<std::int64_t>(segments);
        }
        ++segments;
        moved_lines.emplace_back(first.c.fix.igc_line, to_line);
      }
      a = b;
    }
    if (moved.empty()) return;
    for (Candidate& c : cands_) c.seq = 0;
    cands_.insert(cands_.end(), moved.begin(), moved.end());
    std::stable_sort(cands_.begin(), cands_.end(),
                     [](const Candidate& x, const Candidate& y) { return x.fix.t_s < y.fix.t_s; });
    std::vector<Candidate> ordered;
    ordered.reserve(cands_.size());
    std::size_t duplicates = 0;
    std::vector<std::size_t> blocks(segments, 0);  // runs of each segment's fixes in time order
    for (const Candidate& c : cands_) {
      if (!ordered.empty() && ordered.back().fix.t_s == c.fix.t_s) {
        const Fix& o = ordered.back().fix;
        if (o.lat_deg != c.fix.lat_deg || o.lon_deg != c.fix.lon_deg) {
          refuse_order(c.fix.igc_line, "holds a different fix at " + hms(c.raw_s) + " than line " +
                                           std::to_string(o.igc_line));
        }
        ++duplicates;
        continue;
      }
      if (ordered.empty() || ordered.back().seq != c.seq) {
        if (c.seq > 0 && ++blocks[static_cast<std::size_t>(c.seq)] > 1) {
          refuse_order(c.fix.igc_line,
                       "is out of time order and other fixes lie inside the time span of its "
                       "segment (lines " +
                           std::to_string(moved_lines[static_cast<std::size_t>(c.seq) - 1].first) +
                           "-" +
                           std::to_string(moved_lines[static_cast<std::size_t>(c.seq) - 1].second) +
                           "): the segments interleave, they are not concatenated logs");
        }
      }
      ordered.push_back(c);
    }
    cands_ = std::move(ordered);
    std::string where;
    for (const auto& [from, to] : moved_lines) {
      where += (where.empty() ? "" : ", ") + std::to_string(from) + "-" + std::to_string(to);
    }
    sink_.add("reordered", moved_lines.front().first, kWarning,
              "the file holds " + std::to_string(segments) +
                  " segments written out of time order (fixes on lines " + where +
                  " come before the fixes above them): all fixes ordered by time, " +
                  std::to_string(duplicates) +
                  " duplicate(s) dropped; the score is of the reordered track");
  }

  [[noreturn]] void refuse_order(std::int64_t line, const std::string& what) const {
    throw core::InputError(core::where(path_, static_cast<std::size_t>(line)),
                           "fixes out of time order: this line " + what +
                               ": refused (sort the fixes by time or split the file)");
  }

  void spike(const Fix& f, const Fix& from, const char* what) {
    const double d_m = distance_m(from, f);
    const auto dt = std::max<std::int64_t>(1, std::llabs(f.t_s - from.t_s));
    sink_.add("speed spike", f.igc_line, kWarning,
              std::string("speed spike: ") + format_fixed(d_m / 1000.0, 2) +
                  " km from the fix on line " + std::to_string(from.igc_line) + " in " +
                  std::to_string(dt) + " s (" + format_fixed(d_m / static_cast<double>(dt), 0) +
                  " m/s) " + what + ": fix dropped from scoring");
    Fix s = f;
    s.spike = true;
    igc_.spikes.push_back(s);
  }

  /** Drops speed spikes: fixes unreachable from the last good fix when the track comes back within
   *  kMaxSpikeRun fixes. A jump the track does not come back from is a discontinuity and is kept,
   *  unless only a few fixes precede it (a stale position at power-on). */
  void remove_spikes() {
    std::vector<Fix>& out = igc_.fixes;
    out.reserve(cands_.size());
    const std::size_t n = cands_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Fix& f = cands_[i].fix;
      if (out.empty() || reachable(out.back(), f)) {
        out.push_back(f);
        continue;
      }
      const Fix& good = out.back();
      std::size_t back = 0;  // first fix after the excursion
      for (std::size_t k = i + 1; k < n && k <= i + kMaxSpikeRun; ++k) {
        if (reachable(good, cands_[k].fix) && !reachable(cands_[k - 1].fix, cands_[k].fix)) {
          back = k;
          break;
        }
      }
      if (back != 0 || i + 1 == n) {
        const std::size_t end = back != 0 ? back : n;
        for (std::size_t k = i; k < end; ++k) spike(cands_[k].fix, good, "and back");
        i = end - 1;
        continue;
      }
      if (out.size() < kMinUsableFixes && i + 1 < n && reachable(f, cands_[i + 1].fix)) {
        for (const Fix& stale : out) spike(stale, f, "before the track starts");
        out.clear();
        out.push_back(f);
        continue;
      }
      const double d_m = distance_m(good, f);
      if (d_m > 1000.0) {
        const auto dt = std::max<std::int64_t>(1, f.t_s - good.t_s);
        sink_.add("track discontinuity", f.igc_line, kWarning,
                  "position jumps " + format_fixed(d_m / 1000.0, 2) + " km in " +
                      std::to_string(dt) + " s from line " + std::to_string(good.igc_line) +
                      " and stays: kept as a track discontinuity");
      }
      out.push_back(f);
    }
    std::sort(igc_.spikes.begin(), igc_.spikes.end(),
              [](const Fix& a, const Fix& b) { return a.igc_line < b.igc_line; });
  }

  /** Marks altitude outliers of one channel (src/xc/README.md §Altitude outliers): a run of at
   *  most kMaxSpikeRun fixes whose altitude is out of a glider's reach (kAltitudeOutlierSlackM +
   *  kAltitudeOutlierRateMps x dt) from the last good fix, after which the altitude jumps back
   *  (out of reach of the run's last fix, within reach of the good one): a jump out and a jump
   *  back, as for speed spikes. Their altitude is replaced by interpolation in time between the
   *  good fixes either side; the position stays. A step the altitude does not come back from is
   *  kept (a logger re-calibrating its baro, say). */
  void mark_altitude_outliers(double Fix::*alt, bool Fix::*flag, const char* channel) {
    std::vector<Fix>& fx = igc_.fixes;
    const std::size_t n = fx.size();
    auto within_reach = [&](const Fix& a, const Fix& b) {
      const auto dt = static_cast<double>(b.t_s - a.t_s);
      return std::abs(b.*alt - a.*alt) <= kAltitudeOutlierSlackM + kAltitudeOutlierRateMps * dt;
    };
    std::size_t good = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (within_reach(fx[good], fx[i])) {
        good = i;
        continue;
      }
      std::size_t back = 0;  // first fix within reach again
      for (std::size_t k = i + 1; k < n && k <= i + kMaxSpikeRun; ++k) {
        if (within_reach(fx[good], fx[k]) && !within_reach(fx[k - 1], fx[k])) {
          back = k;
          break;
        }
      }
      if (back == 0) {
        good = i;
        continue;
      }
      const Fix& g = fx[good];
      const Fix& b = fx[back];
      double worst = fx[i].*alt;
      for (std::size_t k = i; k < back; ++k) {
        if (std::abs(fx[k].*alt - g.*alt) > std::abs(worst - g.*alt)) worst = fx[k].*alt;
      }
      const auto dt = std::max<std::int64_t>(1, fx[i].t_s - g.t_s);
      const double jump = fx[i].*alt - g.*alt;
      const std::string lines = back - i == 1 ? "line " + std::to_string(fx[i].igc_line)
                                              : "lines " + std::to_string(fx[i].igc_line) + "-" +
                                                    std::to_string(fx[back - 1].igc_line);
      sink_.add("altitude outlier", fx[i].igc_line, kWarning, [&] {
        return std::string(channel) + " altitude outlier on " + lines + " (" +
               std::to_string(back - i) + (back - i == 1 ? " fix" : " fixes") + ", up to " +
               format_fixed(worst, 0) + " m): " + format_fixed(jump, 0) + " m from " +
               format_fixed(g.*alt, 0) + " m on line " + std::to_string(g.igc_line) + " in " +
               std::to_string(dt) + " s (" +
               format_fixed(std::abs(jump) / static_cast<double>(dt), 0) +
               " m/s; no glider climbs or sinks over " + format_fixed(kAltitudeOutlierSlackM, 0) +
               " m + " + format_fixed(kAltitudeOutlierRateMps, 0) + " m/s x dt), back to " +
               format_fixed(b.*alt, 0) + " m on line " + std::to_string(b.igc_line) +
               ": left out of altitude statistics, barogram and 3-D plate (interpolated), "
               "position kept";
      });
      const auto span = static_cast<double>(b.t_s - g.t_s);
      for (std::size_t k = i; k < back; ++k) {
        const double w = static_cast<double>(fx[k].t_s - g.t_s) / span;
        fx[k].*alt = g.*alt + w * (b.*alt - g.*alt);
        fx[k].*flag = true;
      }
      good = back;
      i = back;
    }
  }

  void finish_header() {
    igc_.glider = glider_type_;
    if (!glider_id_.empty()) {
      igc_.glider += igc_.glider.empty() ? glider_id_ : " (" + glider_id_ + ")";
    }
  }

  std::string_view text_;
  const std::string& path_;
  IgcFile igc_;
  DiagnosticSink sink_;
  std::vector<Extension> exts_;
  std::vector<Candidate> cands_;
  struct Backward {
    Candidate c;
    std::int64_t prev_line = 0, prev_raw_s = 0;  // the fix it went back from
  };
  std::vector<Backward> backward_;  // fixes that went back in time (order_segments)
  std::int64_t sequenced_ = 0;      // B records that reached sequence()
  std::string glider_type_, glider_id_;
  std::string_view first_b_;                            // the first B record as written
  std::int64_t first_b_line_ = 0, same_b_records_ = 0;  // its line, and B records equal to it
  std::int64_t line_no_ = 0, last_b_line_ = 0, day_ = 0;
  bool g_present_ = false, saw_igc_record_ = false;
};

}  // namespace

std::string windows1252_to_utf8(std::string_view text) {
  // 0x80-0x9F per the Unicode mapping of cp1252 (unicode.org/Public/MAPPINGS, CP1252.TXT);
  // 0x81, 0x8D, 0x8F, 0x90, 0x9D are undefined.
  static constexpr std::array<std::uint16_t, 32> kHigh{
      0x20AC, 0xFFFD, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160,
      0x2039, 0x0152, 0xFFFD, 0x017D, 0xFFFD, 0xFFFD, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022,
      0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0xFFFD, 0x017E, 0x0178};
  std::string out;
  out.reserve(text.size() * 2);
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    std::uint32_t cp = c;
    if (c >= 0x80 && c <= 0x9F) cp = kHigh[c - 0x80];
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  return out;
}

std::string fix_time_utc(const std::string& date, std::int64_t t_s) {
  const std::int64_t day = t_s >= 0 ? t_s / kDayS : -((-t_s + kDayS - 1) / kDayS);
  const std::string time = hms(t_s) + "Z";
  int y = 0, m = 0, d = 0;
  if (date.size() != 10 || std::sscanf(date.c_str(), "%d-%d-%d", &y, &m, &d) != 3) return time;
  // Civil date arithmetic (H. Hinnant, "chrono-Compatible Low-Level Date Algorithms").
  auto days_from_civil = [](std::int64_t yy, unsigned mm, unsigned dd) {
    yy -= mm <= 2;
    const std::int64_t era = (yy >= 0 ? yy : yy - 399) / 400;
    const auto yoe = static_cast<unsigned>(yy - era * 400);
    const unsigned doy = (153 * (mm > 2 ? mm - 3 : mm + 9) + 2) / 5 + dd - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
  };
  std::int64_t z = days_from_civil(y, static_cast<unsigned>(m), static_cast<unsigned>(d)) + day;
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned dd = doy - (153 * mp + 2) / 5 + 1;
  const unsigned mm = mp < 10 ? mp + 3 : mp - 9;
  const std::int64_t yy = static_cast<std::int64_t>(yoe) + era * 400 + (mm <= 2);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT", static_cast<long long>(yy), mm, dd);
  return buf + time;
}

IgcFile parse_igc(std::string_view text, const std::string& path) {
  return Parser(text, path).run();
}

IgcFile read_igc(const std::filesystem::path& path) {
  const core::FileText text(path, kMaxIgcBytes);
  return parse_igc(text.text(), path.string());
}

void merge_in_line_order(std::vector<model::XcDiagnostic>& into,
                         std::vector<model::XcDiagnostic> more) {
  into.insert(into.end(), std::make_move_iterator(more.begin()),
              std::make_move_iterator(more.end()));
  std::stable_sort(into.begin(), into.end(),
                   [](const auto& a, const auto& b) { return a.line < b.line; });
}

std::string hms(std::int64_t t_s) {
  const std::int64_t s = ((t_s % kDayS) + kDayS) % kDayS;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", static_cast<int>(s / 3600),
                static_cast<int>(s / 60 % 60), static_cast<int>(s % 60));
  return buf;
}

}  // namespace optiline::xc
