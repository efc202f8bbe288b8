#pragma once
/** Which earth model distances are measured on: the rule set's choice, recorded in the score
 *  (JSON names in one place; geo::EarthModel is this enum, so the engine and the result share it
 *  and a rule or result file with another name is refused). */
#include "model/json.hpp"

namespace optiline::model {

/** The FAI sphere (haversine, R = 6371.0 km) or the WGS84 ellipsoid (Karney's geodesic). */
enum class EarthModel { kFaiSphere, kWgs84 };
OPTILINE_JSON_ENUM(EarthModel, {{EarthModel::kFaiSphere, "sphere"}, {EarthModel::kWgs84, "wgs84"}})

}  // namespace optiline::model
