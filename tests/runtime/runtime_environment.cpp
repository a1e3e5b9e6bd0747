// One QCoreApplication for the whole runtime_tests run (event loops for the grabber's queued
// signals, QProcess for the killed-recorder test), created by a GoogleTest environment because
// runtime_tests links GTest::gtest_main.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <memory>

namespace {

class CoreEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    static int argc = 1;
    static char name[] = "runtime_tests";
    static char* argv[] = {name, nullptr};
    app_ = std::make_unique<QCoreApplication>(argc, argv);
  }
  void TearDown() override { app_.reset(); }

 private:
  std::unique_ptr<QCoreApplication> app_;
};

[[maybe_unused]] ::testing::Environment* const kCoreEnvironment =
    ::testing::AddGlobalTestEnvironment(new CoreEnvironment);

}  // namespace
