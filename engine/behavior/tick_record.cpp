#include "behavior/tick_record.h"

namespace visgrasp {

const char* behaviorName(Behavior b) {
  switch (b) {
    case Behavior::Idle: return "idle";
    case Behavior::Search: return "search";
    case Behavior::ApproachFar: return "approach_far";
    case Behavior::ApproachNear: return "approach_near";
    case Behavior::Grasp: return "grasp";
    case Behavior::Avoid: return "avoid";
    case Behavior::Safety: return "safety";
    case Behavior::Done: return "done";
  }
  return "?";
}

}  // namespace visgrasp
