// Run file formats (README "Runs"): GPX 1.0 and 1.1, Garmin TCX and FIT through GPSBabel. Each
// file is written here the way the recorder or exporter writes it, from fixes chosen in course
// coordinates (placed on the earth by the course's frame); the readers must give those fixes
// back, and the first fix, at the course origin's own latitude and longitude, must be (0, 0).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>

#include "../ski/ski_test_support.hpp"
#include "coach/run_track.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/subprocess.hpp"
#include "ski/course_geo.hpp"

namespace optiline::coach {
namespace {

using ski::test::expect_error;

namespace fs = std::filesystem;
using ski::test::course_from;

const char* kCourse = R"("name": "formats test",
  "slope_deg": 15, "corridor": {"x_min": -15, "x_max": 15}, "start": {"x": 0, "y": 0},
  "gates": [{"x": 2, "y": 40, "pass": "right", "width": 8}],
  "finish": {"x_min": -5, "x_max": 5, "y": 100},
  "skier": {"mu": 0.05, "k": 0.003},
  "geo": {"lat": 47.1, "lon": 11.3, "alt": 1500, "bearing_deg": 200})";

const ski::Course& course() {
  static const ski::Course c = course_from(kCourse);
  return c;
}

/** The run every file below holds: 1 Hz (whole seconds, as FIT stores them), weaving down. */
struct Fix {
  int t_s;
  double x, y;
};
std::vector<Fix> fixes() {
  std::vector<Fix> f;
  for (int i = 0; i <= 12; ++i) f.push_back({i, 3 * std::sin(0.8 * i), 8.0 * i});
  return f;
}

struct Geo {
  double lat, lon, alt;
};
Geo geo_of(const Fix& f) {
  if (f.t_s == 0) return {47.1, 11.3, 1500};  // the course origin itself
  const ski::Course& c = course();
  Geo g{};
  ski::CourseProjection(*c.geo, c.slope_deg).to_geo(f.x, f.y, g.lat, g.lon, g.alt);
  return g;
}

std::string time_of(int t_s) {
  char ts[32];
  std::snprintf(ts, sizeof ts, "2026-01-31T10:%02d:%02dZ", t_s / 60, t_s % 60);
  return ts;
}

/** GPX 1.0 as GPSBabel and older loggers write it: name and author under <gpx>, <speed>. */
std::string gpx10() {
  std::ostringstream o;
  o.precision(15);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<gpx version=\"1.0\" creator=\"logger\" xmlns=\"http://www.topografix.com/GPX/1/0\">\n"
       "<name>Run B</name>\n<author>Bea</author>\n<time>2026-01-31T11:00:00Z</time>\n"
       "<bounds minlat=\"47\" minlon=\"11\" maxlat=\"48\" maxlon=\"12\"/>\n"
       "<trk>\n<name>ignored</name>\n<number>1</number>\n<trkseg>\n";
  for (const Fix& f : fixes()) {
    const Geo g = geo_of(f);
    o << "<trkpt lat=\"" << g.lat << "\" lon=\"" << g.lon << "\"><ele>" << g.alt << "</ele><time>"
      << time_of(f.t_s) << "</time><course>200.0</course><speed>" << 8 + f.t_s
      << "</speed><sat>9</sat></trkpt>\n";
  }
  o << "</trkseg>\n</trk>\n</gpx>\n";
  return o.str();
}

/** GPX 1.1: the same under <metadata>, an extension per point, in two segments. */
std::string gpx11() {
  std::ostringstream o;
  o.precision(15);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<gpx version=\"1.1\" creator=\"watch\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
       "<metadata><name>Run A</name><author><name>Ada</name></author></metadata>\n"
       "<trk><name>ignored</name>\n<trkseg>\n";
  for (const Fix& f : fixes()) {
    if (f.t_s == 6) o << "</trkseg>\n<trkseg>\n";
    const Geo g = geo_of(f);
    o << "<trkpt lat=\"" << g.lat << "\" lon=\"" << g.lon << "\"><ele>" << g.alt << "</ele><time>"
      << time_of(f.t_s) << "</time><extensions><hr>150</hr></extensions>"
      << "</trkpt>\n";
  }
  o << "</trkseg>\n</trk>\n</gpx>\n";
  return o.str();
}

/** TCX as Garmin Connect exports it; one Trackpoint without a Position (no fix yet) and two
 *  laps. `head` goes inside <Activity> before the first lap (Id, Notes). */
std::string tcx(const std::string& head = "<Id>2026-01-31T10:00:00Z</Id>\n") {
  std::ostringstream o;
  o.precision(15);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<TrainingCenterDatabase xmlns=\"http://www.garmin.com/xmlschemas/"
       "TrainingCenterDatabase/v2\" xmlns:ns3=\"http://www.garmin.com/xmlschemas/"
       "ActivityExtension/v2\">\n<Activities>\n<Activity Sport=\"Other\">\n"
    << head
    << "<Lap StartTime=\"2026-01-31T10:00:00Z\"><TotalTimeSeconds>6</TotalTimeSeconds>\n"
       "<Track>\n<Trackpoint><Time>2026-01-31T09:59:59Z</Time><HeartRateBpm><Value>120</Value>"
       "</HeartRateBpm></Trackpoint>\n";
  for (const Fix& f : fixes()) {
    if (f.t_s == 7) o << "</Track>\n</Lap>\n<Lap StartTime=\"" << time_of(7) << "\">\n<Track>\n";
    const Geo g = geo_of(f);
    o << "<Trackpoint><Time>" << time_of(f.t_s) << "</Time><Position><LatitudeDegrees>" << g.lat
      << "</LatitudeDegrees><LongitudeDegrees>" << g.lon
      << "</LongitudeDegrees></Position><AltitudeMeters>" << g.alt
      << "</AltitudeMeters><DistanceMeters>" << 8 * f.t_s
      << "</DistanceMeters><Extensions><ns3:TPX><ns3:Speed>8</ns3:Speed></ns3:TPX></Extensions>"
         "</Trackpoint>\n";
  }
  o << "</Track>\n</Lap>\n</Activity>\n</Activities>\n</TrainingCenterDatabase>\n";
  return o.str();
}

/** The run's fixes are those written, to `tol_m`, at the times written; the first is the course
 *  origin exactly unless the file went through a converter that rounds positions. */
void expect_fixes(const RunTrack& run, double tol_m, bool exact_origin = true) {
  const auto want = fixes();
  ASSERT_EQ(run.fixes.size(), want.size()) << run.source;
  if (exact_origin) {
    EXPECT_NEAR(run.fixes[0].x_m, 0.0, 1e-9);
    EXPECT_NEAR(run.fixes[0].y_m, 0.0, 1e-9);
  }
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(run.fixes[i].t_s, want[i].t_s) << run.source << " fix " << i;
    EXPECT_NEAR(run.fixes[i].x_m, want[i].x, tol_m) << run.source << " fix " << i;
    EXPECT_NEAR(run.fixes[i].y_m, want[i].y, tol_m) << run.source << " fix " << i;
  }
}

/** 1-based line of the first `marker` in `text`. */
std::string line_of(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  return std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

fs::path out_dir() {
  const fs::path d = fs::path(OPTILINE_TEST_OUT) / "formats";
  fs::create_directories(d);
  return d;
}

TEST(RunFormats, GpxOneZeroAndOneOneGiveTheFixesWritten) {
  const RunTrack v10 = parse_gpx_run(gpx10(), "b.gpx", course());
  EXPECT_EQ(v10.format, "gpx");
  EXPECT_EQ(v10.name, "Run B");
  EXPECT_EQ(v10.athlete, "Bea");
  expect_fixes(v10, 1e-6);
  const RunTrack v11 = parse_gpx_run(gpx11(), "a.gpx", course());
  EXPECT_EQ(v11.name, "Run A");
  EXPECT_EQ(v11.athlete, "Ada");
  expect_fixes(v11, 1e-6);
}

TEST(RunFormats, TcxGivesTheFixesWrittenAndSkipsPointsWithoutPosition) {
  const RunTrack run = parse_tcx_run(tcx(), "ride.tcx", course());
  EXPECT_EQ(run.format, "tcx");
  EXPECT_EQ(run.name, "2026-01-31T10:00:00Z");  // the Activity's Id
  EXPECT_EQ(run.athlete, "");
  EXPECT_EQ(run.skipped_points, 1);
  expect_fixes(run, 1e-6);
  EXPECT_EQ(parse_tcx_run(tcx("<Id>2026-01-31T10:00:00Z</Id>\n<Notes>GS run 2</Notes>\n"),
                          "ride.tcx", course())
                .name,
            "GS run 2");
  EXPECT_EQ(parse_tcx_run(tcx(""), "dir/ride-3.tcx", course()).name, "ride-3");
}

TEST(RunFormats, LoadRunTellsTheFormatsApartByContent) {
  const fs::path d = out_dir();
  core::write_file_atomic(d / "b.xml", gpx10());
  core::write_file_atomic(d / "r.xml", tcx());
  core::write_file_atomic(d / "c.txt", "t_s,x_m,y_m\n0,0,0\n1,0.5,8\n");
  EXPECT_EQ(load_run((d / "b.xml").string(), course()).name, "Run B");
  EXPECT_EQ(load_run((d / "r.xml").string(), course()).format, "tcx");
  EXPECT_EQ(load_run((d / "c.txt").string(), course()).format, "csv");
}

TEST(RunFormats, TcxDefectsAreClearErrors) {
  expect_error([] { parse_tcx_run(gpx11(), "a.tcx", course()); },
               "a.tcx:2: expected a TCX file (root element <TrainingCenterDatabase>), got <gpx>");
  expect_error([] { parse_tcx_run("<TrainingCenterDatabase><Activities>", "x.tcx", course()); },
               "x.tcx:1: not well-formed XML");
  std::string bad = tcx();
  const std::string at = time_of(4) + "</Time>";
  bad.replace(bad.find(at), at.size(), "2026-01-31 10:00:04 UTC</Time>");
  expect_error([&] { parse_tcx_run(bad, "t.tcx", course()); },
               "t.tcx:" + line_of(bad, "2026-01-31 10:00:04 UTC") +
                   ": expected <Time> like 2026-01-31T10:00:00.5Z in the <Trackpoint>, got "
                   "\"2026-01-31 10:00:04 UTC\"");
  const std::string empty =
      "<?xml version=\"1.0\"?>\n<TrainingCenterDatabase>\n<Activities>\n<Activity "
      "Sport=\"Other\">\n<Id>x</Id>\n<Lap><Track>\n<Trackpoint><Time>2026-01-31T10:00:00Z</Time>"
      "</Trackpoint>\n</Track></Lap>\n</Activity>\n</Activities>\n</TrainingCenterDatabase>\n";
  expect_error([&] { parse_tcx_run(empty, "e.tcx", course()); },
               "e.tcx:4: no <Lap><Track><Trackpoint> with a <Position> in the activity (1 "
               "trackpoints, none with a position)");
  expect_error(
      [] {
        parse_tcx_run("<TrainingCenterDatabase>\n<Activities/></TrainingCenterDatabase>", "n.tcx",
                      course());
      },
      "n.tcx:2: no <Activities><Activity>");
  std::string two = tcx();
  const std::string end = "</Activity>\n";
  two.insert(two.find(end) + end.size(), "<Activity Sport=\"Other\"/>\n");
  expect_error([&] { parse_tcx_run(two, "2.tcx", course()); },
               "2.tcx:3: the TCX file holds 2 activities");
  std::string far = tcx();
  far.replace(far.find("<LatitudeDegrees>") + 17, 2, "48");
  expect_error([&] { parse_tcx_run(far, "f.tcx", course()); }, "not on this course");
}

TEST(RunFormats, GpxWithAnotherRootNamesBothFormats) {
  expect_error([] { parse_gpx_run("<?xml version=\"1.0\"?>\n<kmz/>", "k.gpx", course()); },
               "k.gpx:2: expected a GPX 1.0 or 1.1 file (root element <gpx>) or TCX");
}

/** GPSBabel on PATH, or a failure where CI installs it (OPTILINE_REQUIRE_GPSBABEL=1). */
bool have_gpsbabel() {
  if (core::run_program({"gpsbabel", "-V"}, 4096)) return true;
  const char* required = std::getenv("OPTILINE_REQUIRE_GPSBABEL");
  if (required && std::string(required) == "1") {
    ADD_FAILURE() << "gpsbabel is not on PATH but OPTILINE_REQUIRE_GPSBABEL=1";
  }
  return false;
}

TEST(RunFormats, FitThroughGpsbabelGivesTheGpxFixes) {
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel not installed";
  const fs::path d = out_dir();
  core::write_file_atomic(d / "in.gpx", gpx11());
  const auto made = core::run_program({"gpsbabel", "-i", "gpx", "-f", (d / "in.gpx").string(), "-o",
                                       "garmin_fit", "-F", (d / "lap.bin").string()},
                                      4096);
  ASSERT_TRUE(made && made->status == 0) << (made ? made->err : "");
  // Found by its header, whatever its name (.bin); FIT stores positions in 2^-31 semicircles
  // (9 mm) and altitudes in 0.2 m: 2 cm in course coordinates.
  const RunTrack run = load_run((d / "lap.bin").string(), course());
  EXPECT_EQ(run.format, "fit");
  EXPECT_EQ(run.name, "lap");
  EXPECT_EQ(run.source, (d / "lap.bin").string());
  expect_fixes(run, 0.02, false);
}

TEST(RunFormats, TcxWrittenByGpsbabelGivesTheGpxFixes) {
  // An independent TCX writer: GPSBabel's Training Center output (an activity, 7 decimals:
  // 1 cm), from the GPX 1.1 file.
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel not installed";
  const fs::path d = out_dir();
  core::write_file_atomic(d / "in.gpx", gpx11());
  const auto made =
      core::run_program({"gpsbabel", "-i", "gpx", "-f", (d / "in.gpx").string(), "-o",
                         "gtrnctr,course=0,sport=Other", "-F", (d / "babel.tcx").string()},
                        4096);
  ASSERT_TRUE(made && made->status == 0) << (made ? made->err : "");
  const RunTrack run = load_run((d / "babel.tcx").string(), course());
  EXPECT_EQ(run.format, "tcx");
  EXPECT_EQ(run.skipped_points, 0);
  expect_fixes(run, 0.02, false);
}

TEST(RunFormats, CorruptFitIsGpsbabelsError) {
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel not installed";
  const fs::path p = out_dir() / "bad.fit";
  // A FIT header's size, version and ".FIT" signature, then 16 bytes of junk (28 bytes: sizeof
  // counts the literal's terminating NUL, which is not written).
  static constexpr char kBad[] = "\x0e\x10\x00\x00\x10\x00\x00\x00.FITxxxxxxxxxxxxxxxx";
  core::write_file_atomic(p, std::string(kBad, sizeof kBad - 1));
  expect_error([&] { load_run(p.string(), course()); },
               p.string() + ": GPSBabel could not read this FIT file (exit status 1): ");
}

TEST(RunFormats, FitWithoutGpsbabelSaysWhatToInstall) {
  const fs::path d = out_dir();
  const fs::path empty = d / "empty-path";
  fs::create_directories(empty);
  const fs::path p = d / "run.fit";
  core::write_file_atomic(p, std::string("\x0e\x10\x00\x00\x10\x00\x00\x00.FIT\x00\x00", 14));
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", empty.c_str(), 1);
  expect_error([&] { load_run(p.string(), course()); },
               p.string() + ": FIT files need GPSBabel: apt-get install gpsbabel");
  ::setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace optiline::coach
