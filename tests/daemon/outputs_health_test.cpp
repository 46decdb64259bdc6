// The health state machine seen through what the outputs publish: the ApplianceState the runner
// reports, the Modbus status and fault registers a real client reads, and the light pattern.
// A lost camera and a lost controller heartbeat must change all of them.
#include "daemon/outputs/outputs_runner.hpp"
#include "drivers/gpio/light_pattern.hpp"

#include <gtest/gtest.h>
#include <modbus.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace handgrid::daemon {
namespace {

using drivers::CameraHealth;
using drivers::CameraState;
using drivers::LightPattern;

// Health codes and bits as docs/modbus.md documents the registers.
constexpr std::uint16_t kRunning = 1, kDegraded = 2, kFault = 3;
constexpr std::uint16_t kTrackingEnabledBit = 1u << 4, kBothHandsBits = (1u << 5) | (1u << 6);
constexpr std::uint16_t kCameraLostBit = 1u << 0, kStalledBit = 1u << 2, kHeartbeatBit = 1u << 3,
                        kRecognitionOffBit = 1u << 5;

class OutputsHealth : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.modbus.tcp.enabled = true;
    config_.modbus.tcp.address = "127.0.0.1";
    config_.modbus.tcp.port = 0;
    config_.modbus.tcp.write_allowlist = {"127.0.0.1"};
    config_.modbus.heartbeat_timeout_us = 300'000;
    config_.health_stall_timeout_us = 400'000;
    config_.recognition_enabled = false;
    cameras_ = {{"/dev/handgrid-cam0", streaming()}, {"/dev/handgrid-cam1", streaming()}};
    runner_ = std::make_unique<OutputsRunner>(config_, false, [this] {
      std::lock_guard lock(cameras_mutex_);
      return cameras_;
    });
    runner_->start();
    // The main thread's part: a new pair every 10 ms while `tracking_` holds.
    feeder_ = std::thread([this] {
      PipelineSnapshot snapshot;
      snapshot.left.valid = snapshot.right.valid = true;
      snapshot.fps = 60;
      while (!stop_) {
        if (tracking_) ++snapshot.pairs_processed;
        runner_->offer(snapshot);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    client_ = modbus_new_tcp("127.0.0.1", runner_->modbus_tcp_port());
    ASSERT_NE(client_, nullptr);
    ASSERT_EQ(modbus_connect(client_), 0) << modbus_strerror(errno);
  }
  void TearDown() override {
    stop_ = true;
    feeder_.join();
    if (client_) {
      modbus_close(client_);
      modbus_free(client_);
    }
    runner_->stop();
  }

  static CameraHealth streaming() { return {CameraState::streaming, 0, 0, 0, ""}; }
  void set_camera(std::size_t i, CameraState state) {
    std::lock_guard lock(cameras_mutex_);
    cameras_[i].health.state = state;
  }
  // Polls the runner's report until its health is `wanted`, with a generous deadline.
  OutputsRunner::Report wait_for(drivers::Health wanted) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    auto report = runner_->report();
    while (report.state.health != wanted && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      report = runner_->report();
    }
    return report;
  }
  // Status word and fault bits as a Modbus client reads them (input registers 0 and 1).
  std::pair<std::uint16_t, std::uint16_t> read_status() {
    std::uint16_t registers[2] = {0, 0};
    EXPECT_EQ(modbus_read_input_registers(client_, 0, 2, registers), 2) << modbus_strerror(errno);
    return {registers[0], registers[1]};
  }
  // Polls the Modbus registers until the status word's health is `health`.
  std::pair<std::uint16_t, std::uint16_t> wait_for_registers(std::uint16_t health) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    auto status = read_status();
    while ((status.first & 0xF) != health && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      status = read_status();
    }
    return status;
  }

  DaemonConfig config_;
  std::mutex cameras_mutex_;
  std::vector<CameraReport> cameras_;
  std::unique_ptr<OutputsRunner> runner_;
  std::atomic<bool> tracking_{true};
  std::atomic<bool> stop_{false};
  std::thread feeder_;
  modbus_t* client_ = nullptr;
};

TEST_F(OutputsHealth, BothCamerasTrackingIsRunningEverywhere) {
  const auto report = wait_for(drivers::Health::running);
  EXPECT_EQ(report.state.health, drivers::Health::running);
  EXPECT_EQ(report.reason, "");
  EXPECT_EQ(drivers::pattern_for(report.state), LightPattern::both_hands);
  const auto [status, faults] = wait_for_registers(kRunning);
  EXPECT_EQ(status, kRunning | kTrackingEnabledBit | kBothHandsBits);
  // Recognition is off in this configuration: reported, not a degradation.
  EXPECT_EQ(faults, kRecognitionOffBit);
}

TEST_F(OutputsHealth, ALostCameraDegradesThenNoCameraIsAFault) {
  wait_for(drivers::Health::running);
  set_camera(1, CameraState::lost);
  auto report = wait_for(drivers::Health::degraded);
  EXPECT_EQ(report.state.health, drivers::Health::degraded);
  EXPECT_EQ(report.reason, "camera cam1 (/dev/handgrid-cam1) lost: tracking on cam0 only");
  EXPECT_EQ(drivers::pattern_for(report.state), LightPattern::degraded);
  auto [status, faults] = wait_for_registers(kDegraded);
  EXPECT_EQ(status & 0xF, kDegraded);
  EXPECT_EQ(faults, kCameraLostBit | kRecognitionOffBit);

  // The second camera gone too, and with it the pairs.
  set_camera(0, CameraState::reopening);
  tracking_ = false;
  report = wait_for(drivers::Health::fault);
  EXPECT_EQ(report.state.health, drivers::Health::fault);
  EXPECT_NE(report.reason.find("no camera delivers frames"), std::string::npos) << report.reason;
  EXPECT_EQ(drivers::pattern_for(report.state), LightPattern::fault_tracking);
  std::tie(status, faults) = wait_for_registers(kFault);
  EXPECT_EQ(status & 0xF, kFault);
  EXPECT_EQ(faults & kCameraLostBit, kCameraLostBit);
  // Past the 400 ms stall timeout without a pair, the stall is named too.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((read_status().second & kStalledBit) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(read_status().second & kStalledBit, kStalledBit);
  EXPECT_NE(runner_->report().reason.find("no frame pair tracked for"), std::string::npos);

  // Both back: running again.
  set_camera(0, CameraState::streaming);
  set_camera(1, CameraState::streaming);
  tracking_ = true;
  EXPECT_EQ(wait_for(drivers::Health::running).state.health, drivers::Health::running);
}

TEST_F(OutputsHealth, ALostControllerHeartbeatIsAFaultWithItsOwnBlink) {
  wait_for(drivers::Health::running);
  // The controller writes its heartbeat a few times, then falls silent past the 300 ms timeout.
  for (std::uint16_t beat = 1; beat <= 5; ++beat) {
    ASSERT_EQ(modbus_write_register(client_, 0, beat), 1) << modbus_strerror(errno);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(runner_->report().state.health, drivers::Health::running);
  }
  const auto report = wait_for(drivers::Health::fault);
  EXPECT_EQ(report.state.health, drivers::Health::fault);
  EXPECT_EQ(report.reason, "controller heartbeat lost");
  EXPECT_EQ(report.state.fault_bits & kHeartbeatBit, kHeartbeatBit);
  EXPECT_EQ(drivers::pattern_for(report.state), LightPattern::fault_heartbeat);
  const auto [status, faults] = wait_for_registers(kFault);
  EXPECT_EQ(status & 0xF, kFault);
  EXPECT_EQ(faults, kHeartbeatBit | kRecognitionOffBit);

  // A new write ends the fault.
  ASSERT_EQ(modbus_write_register(client_, 0, 6), 1);
  EXPECT_EQ(wait_for(drivers::Health::running).state.health, drivers::Health::running);
}

TEST_F(OutputsHealth, ARejectedReloadRaisesTheConfigBitUntilAGoodOne) {
  wait_for(drivers::Health::running);
  runner_->set_config_rejected(true);
  const auto report = wait_for(drivers::Health::degraded);
  EXPECT_EQ(report.state.fault_bits & drivers::fault_config, drivers::fault_config);
  EXPECT_NE(report.reason.find("reload rejected"), std::string::npos) << report.reason;
  runner_->set_config_rejected(false);
  EXPECT_EQ(wait_for(drivers::Health::running).state.fault_bits & drivers::fault_config, 0);
}

}  // namespace
}  // namespace handgrid::daemon
