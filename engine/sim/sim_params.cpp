// Parameters of engine/sim (declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> simParams() { return {}; }

}  // namespace visgrasp
