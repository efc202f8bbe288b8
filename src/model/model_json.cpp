#include "model/ski_result.hpp"
#include "model/xc_score.hpp"
