#include "behavior/tick_record.h"

// Marks the names for lupdate: the window shows a switch's behaviours translated (no Qt here).
#define QT_TRANSLATE_NOOP(context, text) text

namespace visgrasp {

const char* behaviorName(Behavior b) {
  switch (b) {
    case Behavior::Idle:
      return QT_TRANSLATE_NOOP("visgrasp::events", "idle");
    case Behavior::Search:
      return QT_TRANSLATE_NOOP("visgrasp::events", "search");
    case Behavior::ApproachFar:
      return QT_TRANSLATE_NOOP("visgrasp::events", "approach_far");
    case Behavior::ApproachNear:
      return QT_TRANSLATE_NOOP("visgrasp::events", "approach_near");
    case Behavior::Grasp:
      return QT_TRANSLATE_NOOP("visgrasp::events", "grasp");
    case Behavior::Avoid:
      return QT_TRANSLATE_NOOP("visgrasp::events", "avoid");
    case Behavior::Safety:
      return QT_TRANSLATE_NOOP("visgrasp::events", "safety");
    case Behavior::Done:
      return QT_TRANSLATE_NOOP("visgrasp::events", "done");
  }
  return "?";
}

}  // namespace visgrasp
