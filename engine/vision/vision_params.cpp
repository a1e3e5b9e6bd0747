// Parameters of engine/vision (declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> visionParams() { return {}; }

}  // namespace visgrasp
