#pragma once
// LinkTest: a SerialLink (host) talking to a RobotEndpoint (robot) over a real pty, the host
// opening a stable symlink path that makeRobot() re-points to each new pty.
#include <gtest/gtest.h>

#include <memory>

#include "pty_fixture.h"
#include "robot/robot_endpoint.h"
#include "robot/serial_link.h"

class LinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    visgrasp::test::ensureApp();
    settings.port = link.qpath();
    settings.watchdog_timeout_ms = 300;
    settings.reconnect_interval_ms = 100;
    settings.heartbeat_period_ms = 50;
    settings.robot_command_timeout_ms = 250;
    settings.state_period_ms = 20;
    robot_settings.firmware = "test-robot";
    makeRobot();
  }
  void TearDown() override {
    // The tests connect lambdas that capture their locals, gone by now.
    QObject::disconnect(&host, nullptr, nullptr, nullptr);
    if (robot) QObject::disconnect(robot.get(), nullptr, nullptr, nullptr);
    host.close();
    robot.reset();
  }
  // A new pty behind the link path, with a new robot endpoint on its master side.
  void makeRobot() {
    robot.reset();
    pty = std::make_unique<visgrasp::test::Pty>();
    link.pointTo(*pty);
    robot = std::make_unique<visgrasp::robot::RobotEndpoint>(robot_settings);
    ASSERT_TRUE(robot->attachFd(pty->master(), false));
  }
  void openHost() { host.open(settings); }
  // Streaming with a State of this session in hand: what a moving command needs.
  bool waitStreaming(int timeout_ms = 5000) {
    return visgrasp::test::waitFor(
        [&] {
          return host.state() == visgrasp::robot::LinkState::Streaming &&
                 host.snapshot().robot.has_value();
        },
        timeout_ms);
  }

  visgrasp::test::PtyLink link;
  std::unique_ptr<visgrasp::test::Pty> pty;
  visgrasp::robot::EndpointSettings robot_settings;
  std::unique_ptr<visgrasp::robot::RobotEndpoint> robot;
  visgrasp::robot::LinkSettings settings;
  visgrasp::robot::SerialLink host;
};
