#include "runtime/robot.h"

namespace visgrasp {

SimRobot::SimRobot(const WorldConfig& world, double latency, QObject* parent)
    : Robot(parent), port_(world, latency) {}

bool SimRobot::start(QString* /*error*/) {
  emit linkStateChanged(tr("simulated"));
  return true;
}

}  // namespace visgrasp
