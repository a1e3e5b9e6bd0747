// Parameters of engine/behavior (declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> behaviorParams() { return {}; }

}  // namespace visgrasp
