// The daemon's data path and health on the replay when one camera stops and comes back
// (cameras.replay.hold_camera, hold_for_ms): the other camera tracks alone with its positions
// flagged one-camera, the health is degraded (never fault) naming the lost camera, the outputs
// say so, and everything is back to running once the camera's frames pair again.
#include "daemon/daemon_setup.hpp"
#include "daemon/outputs/outputs_runner.hpp"
#include "tests/test_time_scale.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace handgrid::daemon {
namespace {

const std::filesystem::path kShare = HANDGRID_BUILD_DIR "/share/handgrid";

TEST(OneCameraLost, TracksOnTheOtherCameraDegradedThenRunningAgain) {
  DaemonConfig config;
  config.replay_recording = kShare / "recordings/sim-default";
  config.replay_recorded_speed = true;  // paced at 60 fps, as the daemon runs it
  config.replay_loop = true;
  config.recognition_enabled = false;
  config.replay_hold_after_frames = 120;  // two seconds of both cameras
  config.replay_hold_camera = 1;
  config.replay_hold_for_us = 3'000'000;
  config.health_stall_timeout_us = 1'000'000;
  RunningPipeline running = make_pipeline(config, {});
  TrackingPipeline& pipeline = *running.pipeline;
  OutputsRunner outputs(config, false, [&pipeline] { return pipeline.camera_reports(); });
  outputs.start();
  pipeline.start();

  enum class Phase { before, degraded, running_again } phase = Phase::before;
  std::uint64_t one_camera_positions = 0, flagged_in_outputs = 0;
  std::string degraded_reason, fault_reason, lost_camera_state;
  std::uint64_t sets_at_degraded = 0, sets_at_end_of_degraded = 0;
  const auto deadline = std::chrono::steady_clock::now() + test::scaled(std::chrono::seconds(90));
  while (phase != Phase::running_again && std::chrono::steady_clock::now() < deadline) {
    const PipelineSnapshot snapshot = pipeline.snapshot();
    outputs.offer(snapshot);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const OutputsRunner::Report report = outputs.report();
    const drivers::Health health = report.state.health;
    if (health == drivers::Health::fault && fault_reason.empty()) fault_reason = report.reason;
    if (phase == Phase::before && health == drivers::Health::degraded) {
      phase = Phase::degraded;
      degraded_reason = report.reason;
      sets_at_degraded = report.snapshot.pairs_processed;
      lost_camera_state = drivers::camera_state_name(pipeline.camera_reports()[1].health.state);
    }
    if (phase == Phase::degraded) {
      for (const auto* hand : {&report.state.left, &report.state.right}) {
        flagged_in_outputs += hand->valid && hand->one_camera ? 1 : 0;
      }
      if (report.snapshot.cameras_in_set == 1 &&
          (report.snapshot.left.one_camera || report.snapshot.right.one_camera)) {
        ++one_camera_positions;
      }
      // The verdict can come a tick before the snapshot with the first pair reaches the outputs.
      if (health == drivers::Health::running && report.snapshot.cameras_in_set == 2) {
        phase = Phase::running_again;
        sets_at_end_of_degraded = report.snapshot.pairs_processed;
        EXPECT_FALSE(report.state.left.one_camera || report.state.right.one_camera);
      }
    }
  }
  const PipelineSnapshot last = pipeline.snapshot();
  pipeline.stop();
  outputs.stop();

  EXPECT_EQ(fault_reason, "") << "the health went to fault";
  ASSERT_NE(phase, Phase::before) << "the health never went degraded";
  EXPECT_EQ(degraded_reason, "camera cam1 (replay:cam1) lost: tracking on cam0 only");
  EXPECT_EQ(lost_camera_state, "lost");
  EXPECT_EQ(phase, Phase::running_again) << "never back to running after the hold";
  // The loop went on through the hold (3 s at 60 fps from cam0 alone; under the emulator the
  // loop is slower than the replay, which skips what it cannot take), and the outputs saw the
  // hands flagged.
  const std::uint64_t sets_in_hold = test::time_scale() == 1 ? 100 : 10;
  EXPECT_GT(sets_at_end_of_degraded - sets_at_degraded, sets_in_hold);
  EXPECT_GT(last.single_camera_sets, sets_in_hold);
  EXPECT_GT(one_camera_positions, 10u);
  EXPECT_GT(flagged_in_outputs, 10u);
}

}  // namespace
}  // namespace handgrid::daemon
