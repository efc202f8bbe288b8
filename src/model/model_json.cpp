// The one definition of every model struct's JSON reading and writing (OPTILINE_JSON_TYPE in
// model/json.hpp): each header that declares a struct with it is included here.
#define OPTILINE_JSON_DEFINE
#include "model/backend_info.hpp"
#include "model/ski_result.hpp"
#include "model/ski_run.hpp"
#include "model/ski_sweep.hpp"
#include "model/xc_airspace.hpp"
#include "model/xc_score.hpp"
#include "model/xc_terrain.hpp"
