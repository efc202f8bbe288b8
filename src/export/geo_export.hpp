#pragma once
/** Map exports of a score: GeoJSON (RFC 7946), KML 2.2 (OGC 07-147r2, opens in Google Earth) and
 *  GPX 1.1 (topografix.com/GPX/1/1). Each holds the scored track and the best solution's
 *  turnpoints, legs and closing segment; all text is escaped and the output is deterministic
 *  (coordinates rounded to 1e-7 degrees, about 1 cm; altitudes to 0.1 m). */
#include <string>

#include "core/text.hpp"
#include "model/xc_score.hpp"

namespace optiline::exports {

/** A GeoJSON FeatureCollection, [lon, lat, alt] order: the track LineString, turnpoints, closing
 *  points and start/finish as Points, legs and the closing segment as LineStrings; properties.kind
 *  is track, turnpoint, closing, start, finish, leg or closing_segment. */
std::string to_geojson(const model::XcScore& score);

/** A KML 2.2 document: styled track with absolute altitudes, legs, closing segment, turnpoints. */
std::string to_kml(const model::XcScore& score);

/** A GPX 1.1 file: the track with times and elevations, turnpoints and endpoints as waypoints. */
std::string to_gpx(const model::XcScore& score);

using core::xml_escape;  // core/text.hpp

}  // namespace optiline::exports
