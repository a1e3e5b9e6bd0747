#pragma once
// The robot as the engine sees it: one interface for the in-process simulated robot and the
// serial robot (ViSP's vpRobot). Lives in the engine thread; the engine cannot tell which it drives.
// It is the closed loop's RobotPort, with the signals the engine needs for holds and e-stops.
#include <QObject>
#include <QString>
#include <memory>

#include "behavior/closed_loop.h"
#include "robot/serial_link.h"
#include "sim/sim_camera.h"

namespace visgrasp {

class Robot : public QObject, public RobotPort {
  Q_OBJECT
 public:
  using QObject::QObject;
  ~Robot() override = default;

  // Starts talking to the robot; false with a message when it cannot.
  virtual bool start(QString* error) = 0;
  // send(), feedback(), advance() as RobotPort says; stop() (e-stop, safety) is never dropped,
  // never delayed behind commands.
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
  // The line to the robot, for the window's link panel (a robot without one sends none): the
  // decoded traffic, one line per frame; the robot's Hello; a port error in the operator's
  // words; the statistics (at most every 100 ms).
  void lineTraffic(const QString& line);
  void lineHello(const visgrasp::robot::HelloAck& hello);
  void linePortError(const QString& message);
  void lineStats(const visgrasp::robot::LinkStats& stats);
};

// The in-process simulated robot: the simulator's world driven directly.
class SimRobot : public Robot {
  Q_OBJECT
 public:
  // `latency`: s from a command's sending to the motors (world.latency).
  explicit SimRobot(const WorldConfig& world, double latency = 0.0, QObject* parent = nullptr);

  bool start(QString* error) override;
  void send(const Command& u, bool close_gripper, quint32 seq) override {
    port_.send(u, close_gripper, seq);
  }
  void stop() override { port_.stop(); }
  RobotFeedback feedback() const override { return port_.feedback(); }
  void advance(double dt) override { port_.advance(dt); }
  QString describe() const override { return tr("simulated robot (in process)"); }

  const World& world() const { return port_.world(); }

 private:
  WorldRobot port_;  // the simulator's own robot port: the same as `simulate` drives
};

}  // namespace visgrasp
