#pragma once
/** A course sweep (`optiline ski COURSE --sweep POINTER=FROM:TO:STEP`): one course field or
 *  more varied over ranges, every variant solved. Written by src/batch, read by the plate. */
#include <optional>
#include <string>
#include <vector>

#include "model/json.hpp"

namespace optiline::model {

/** One swept course field and the values it takes. */
struct SkiSweepAxis {
  std::string pointer;         ///< JSON pointer into the course file, e.g. "/gates/3/x"
  std::vector<double> values;  ///< in sweep order (the field's unit: m, deg, ...)
};
OPTILINE_JSON_TYPE(SkiSweepAxis, pointer, values)

/** One variant: a value per axis and what solving it gave. */
struct SkiSweepVariant {
  std::vector<double> values;           ///< one per axis, in axis order
  std::optional<double> time_s;         ///< best feasible time, s (absent: none or error)
  std::optional<double> max_speed_mps;  ///< highest speed along that line, m/s
  std::string error;                    ///< why the variant is not a valid course (or empty)
  double compute_ms = 0;                ///< wall time of the solve, ms
};
OPTILINE_JSON_TYPE(SkiSweepVariant, values, time_s, max_speed_mps, error, compute_ms)

/** The whole sweep, format "optiline-ski-sweep/1"; variants vary the last axis fastest. */
struct SkiSweep {
  std::string format = "optiline-ski-sweep/1";
  std::string version;  ///< optiline version that wrote it
  std::string course;   ///< course name
  std::string source;   ///< course file (or embedded:NAME)
  std::vector<SkiSweepAxis> axes;
  std::vector<SkiSweepVariant> variants;
};
OPTILINE_JSON_TYPE(SkiSweep, format, version, course, source, axes, variants)

}  // namespace optiline::model
