// The health state machine against the cases an integrator meets: start-up, both cameras, one
// camera gone, a stalled loop, an output failure, a silent controller, a rejected reload.
#include "daemon/health/health_monitor.hpp"

#include <gtest/gtest.h>

namespace {

using handgrid::daemon::HealthInputs;
using handgrid::daemon::HealthMonitor;
using handgrid::daemon::HealthTimeouts;
using handgrid::drivers::Health;
namespace d = handgrid::drivers;

constexpr std::int64_t kStart_us = 1'000'000;

HealthInputs healthy(std::int64_t now_us) {
  HealthInputs in;
  in.now_us = now_us;
  in.cameras_streaming = 2;
  in.last_pair_us = now_us - 16'000;
  return in;
}

TEST(HealthMonitor, BootsUntilTheFirstPairThenRuns) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  HealthInputs in;
  in.now_us = kStart_us + 500'000;
  const auto booting = monitor.evaluate(in);
  EXPECT_EQ(booting.health, Health::booting);
  EXPECT_EQ(booting.fault_bits, 0);

  const auto running = monitor.evaluate(healthy(kStart_us + 1'000'000));
  EXPECT_EQ(running.health, Health::running);
  EXPECT_EQ(running.fault_bits, 0);
  EXPECT_EQ(running.reason, "");
  EXPECT_EQ(monitor.transitions(), 1u);
}

TEST(HealthMonitor, NoFramesAfterTheBootGraceIsAFault) {
  HealthTimeouts t;
  t.boot_grace_us = 5'000'000;
  HealthMonitor monitor(t, kStart_us);
  HealthInputs in;
  in.now_us = kStart_us + 5'000'001;
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::fault);
  EXPECT_NE(r.fault_bits & d::fault_tracking_stalled, 0);
  EXPECT_NE(r.reason.find("no camera delivers frames"), std::string::npos) << r.reason;
}

TEST(HealthMonitor, OneCameraLostIsDegradedWithTheCameraBit) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  auto in = healthy(kStart_us + 20'000'000);
  in.cameras_streaming = 1;
  in.cameras_lost = 1;
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::degraded);
  EXPECT_EQ(r.fault_bits, d::fault_camera_lost);
  EXPECT_EQ(r.reason, "1 of 2 cameras not delivering");
}

TEST(HealthMonitor, ALostCameraIsNamedWithTheCameraTrackingAlone) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  auto in = healthy(kStart_us + 20'000'000);
  in.cameras_streaming = 1;
  in.cameras_lost = 1;
  in.cameras = {{"cam0 (/dev/handgrid-cam0)", true}, {"cam1 (/dev/handgrid-cam1)", false}};
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::degraded);
  EXPECT_EQ(r.fault_bits, d::fault_camera_lost);
  EXPECT_EQ(r.reason, "camera cam1 (/dev/handgrid-cam1) lost: tracking on cam0 only");

  // Both gone: no frame set advances, a fault however the cameras are named.
  in.cameras_streaming = 0;
  in.cameras_lost = 2;
  in.cameras[0].delivering = false;
  in.last_pair_us = kStart_us + 17'000'000;
  const auto none = monitor.evaluate(in);
  EXPECT_EQ(none.health, Health::fault);
  EXPECT_NE(none.reason.find("no camera delivers frames"), std::string::npos) << none.reason;
}

TEST(HealthMonitor, AStalledLoopIsAFaultNamingHowLong) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  monitor.evaluate(healthy(kStart_us + 1'000'000));
  auto in = healthy(kStart_us + 5'000'000);
  in.last_pair_us = kStart_us + 1'984'000;  // 3.016 s ago, past the 2 s stall timeout
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::fault);
  EXPECT_EQ(r.fault_bits, d::fault_tracking_stalled);
  EXPECT_EQ(r.reason, "no frame pair tracked for 3016 ms");
}

TEST(HealthMonitor, OutputFailureAndLostHeartbeatAreFaultsWithBothReasons) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  auto in = healthy(kStart_us + 20'000'000);
  in.output_fault_bits = 1;
  in.heartbeat_required = true;
  in.last_heartbeat_us = in.now_us - 1'500'000;
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::fault);
  EXPECT_EQ(r.fault_bits, d::fault_output | d::fault_heartbeat_lost);
  EXPECT_EQ(r.reason, "an output failed (see `outputs`); controller heartbeat lost");

  in.output_fault_bits = 0;
  in.last_heartbeat_us = in.now_us - 200'000;
  EXPECT_EQ(monitor.evaluate(in).health, Health::running);
}

TEST(HealthMonitor, RejectedReloadAndMissingModelDegradeButKeepTracking) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  auto in = healthy(kStart_us + 20'000'000);
  in.config_rejected = true;
  in.recognition_ok = false;
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::degraded);
  EXPECT_EQ(r.fault_bits, d::fault_config | d::fault_recognition_off);
}

TEST(HealthMonitor, ControllerDisablingTrackingIsReportedAsFault) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  auto in = healthy(kStart_us + 20'000'000);
  in.tracking_enabled = false;
  in.last_pair_us = kStart_us;  // no pairs while disabled: not a stall
  const auto r = monitor.evaluate(in);
  EXPECT_EQ(r.health, Health::fault);
  EXPECT_EQ(r.fault_bits, d::fault_tracking_disabled);
}

TEST(HealthMonitor, StoppingWinsOverEverything) {
  HealthMonitor monitor(HealthTimeouts{}, kStart_us);
  HealthInputs in;
  in.now_us = kStart_us + 60'000'000;
  in.stopping = true;
  EXPECT_EQ(monitor.evaluate(in).health, Health::stopping);
}

}  // namespace
