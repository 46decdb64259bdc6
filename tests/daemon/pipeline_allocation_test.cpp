// The daemon's whole frame path allocates nothing per frame pair once warmed up: capture from the
// replay (JPEG read and decoded into I420), the queues, pairing, tracking, recognition and the
// snapshot. Every global operator new of this test binary is counted, in every thread.
#include "daemon/daemon_setup.hpp"
#include "tests/support/counting_new.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace handgrid::daemon {
namespace {

const std::filesystem::path kShare = HANDGRID_BUILD_DIR "/share/handgrid";

// Polls the snapshot (the daemon's main thread does the same) until `pairs` have been tracked.
bool wait_for_pairs(TrackingPipeline& pipeline, std::uint64_t pairs) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (pipeline.snapshot().pairs_processed < pairs) {
    if (std::chrono::steady_clock::now() > deadline || pipeline.finished()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

TEST(PipelineAllocation, NoHeapAllocationPerFramePairInSteadyState) {
  DaemonConfig config;
  config.replay_recording = kShare / "recordings/sim-default";
  config.replay_recorded_speed = false;  // every recorded frame, as fast as the loop takes them
  config.replay_loop = true;
  config.recognition_model = kShare / "tower-task.model.yaml";
  RunningPipeline running = make_pipeline(config, {});
  ASSERT_TRUE(running.recognising) << running.description;
  TrackingPipeline& pipeline = *running.pipeline;
  pipeline.start();
  // Warm-up: the frame buffers in circulation, the tracker's and the decoder's scratch.
  ASSERT_TRUE(wait_for_pairs(pipeline, 120));
  const long before = handgrid::test::allocations_so_far();
  const std::uint64_t first = pipeline.snapshot().pairs_processed;
  // 300 more pairs: five seconds of the recording.
  const bool reached = wait_for_pairs(pipeline, first + 300);
  const long during = handgrid::test::allocations_so_far() - before;
  const PipelineSnapshot last = pipeline.snapshot();
  pipeline.stop();
  ASSERT_TRUE(reached);
  ASSERT_GT(before, 0) << "the counting operator new is not in use";
  EXPECT_EQ(during, 0) << "over " << last.pairs_processed - first << " frame pairs";
  EXPECT_TRUE(last.left.valid || last.right.valid);
  EXPECT_EQ(last.capture_dropped, 0u);
  EXPECT_EQ(last.unpaired_dropped, 0u);
}

// With cam1 held for good (cameras.replay.hold_camera) cam0's frames are tracked alone; that path
// allocates nothing per frame set either.
TEST(PipelineAllocation, NoHeapAllocationPerOneCameraFrameSetInSteadyState) {
  DaemonConfig config;
  config.replay_recording = kShare / "recordings/sim-default";
  config.replay_recorded_speed = false;
  config.replay_loop = true;
  config.recognition_model = kShare / "tower-task.model.yaml";
  config.replay_hold_after_frames = 60;
  config.replay_hold_camera = 1;
  // Long enough that cam0 starved of CPU on a loaded machine is not taken for lost as well: a
  // camera's loss and return log a line, which allocates.
  config.camera_lost_after_us = 2'000'000;
  RunningPipeline running = make_pipeline(config, {});
  ASSERT_TRUE(running.recognising) << running.description;
  TrackingPipeline& pipeline = *running.pipeline;
  pipeline.start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (pipeline.snapshot().single_camera_sets < 120 && !pipeline.finished() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_GE(pipeline.snapshot().single_camera_sets, 120u) << "cam0 was never tracked alone";
  const long before = handgrid::test::allocations_so_far();
  const std::uint64_t first = pipeline.snapshot().pairs_processed;
  const bool reached = wait_for_pairs(pipeline, first + 300);
  const long during = handgrid::test::allocations_so_far() - before;
  const PipelineSnapshot last = pipeline.snapshot();
  pipeline.stop();
  ASSERT_TRUE(reached);
  EXPECT_EQ(during, 0) << "over " << last.pairs_processed - first << " one-camera frame sets";
  EXPECT_EQ(last.cameras_in_set, 1);
}

}  // namespace
}  // namespace handgrid::daemon
