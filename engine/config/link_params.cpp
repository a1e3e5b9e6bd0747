// Parameters of this module (declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> linkParams() { return {}; }

}  // namespace visgrasp
