#pragma once
// The robot as the engine sees it: one interface for the in-process simulated robot and the
// serial robot (ViSP's vpRobot). Lives in the engine thread; the engine cannot tell which it drives.
#include <QObject>
#include <QString>
#include <memory>

#include "behavior/arbiter.h"
#include "robot/serial_link.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace visgrasp {

class Robot : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  ~Robot() override = default;

  // Starts talking to the robot; false with a message when it cannot.
  virtual bool start(QString* error) = 0;
  // One command per tick; `seq` increases by one each tick.
  virtual void send(const Command& u, bool close_gripper, quint32 seq) = 0;
  // Zero velocity now (e-stop, safety): never dropped, never delayed behind commands.
  virtual void stop() = 0;
  // The latest state the robot reported.
  virtual RobotFeedback feedback() const = 0;
  // Advances simulated time by dt (the simulated robot); no-op for a real robot.
  virtual void advance(double /*dt*/) {}
  virtual QString describe() const = 0;
  // Statistics of the line to the robot (all zero for a robot without one).
  virtual robot::LinkStats linkStats() const { return {}; }
  // A fault the robot reports that forbids motion until it clears (empty: none).
  virtual QString blockingFault() const { return {}; }

 signals:
  void linkStateChanged(const QString& state);
  void problem(const QString& message);
  // The robot stopped, or cannot be trusted to move, for a reason the operator must see before
  // it moves again: the engine holds it at rest until the operator's Start.
  void holdRequested(const QString& reason);
  // The robot's own E-stop: the engine latches its E-stop.
  void estopRequested(const QString& reason);
};

// The in-process simulated robot: the simulator's world driven directly.
class SimRobot : public Robot {
  Q_OBJECT
 public:
  explicit SimRobot(const WorldConfig& world, QObject* parent = nullptr);

  bool start(QString* error) override;
  void send(const Command& u, bool close_gripper, quint32 seq) override;
  void stop() override;
  RobotFeedback feedback() const override;
  void advance(double dt) override;
  QString describe() const override { return tr("simulated robot (in process)"); }

  const World& world() const { return world_; }

 private:
  World world_;
};

}  // namespace visgrasp
