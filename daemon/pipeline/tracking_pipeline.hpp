// The daemon's data path: one capture thread per camera, pairing, and the tracking loop, which
// publishes a snapshot after every pair. Data flows one way; readers never stall the loop.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "algorithms/tracker/hand_tracker.hpp"
#include "daemon/console/calibrate_frame_tap.hpp"
#include "daemon/console/cams_command.hpp"
#include "daemon/pipeline/frame_queue.hpp"
#include "daemon/pipeline/pipeline_snapshot.hpp"
#include "daemon/pipeline/snapshot_buffer.hpp"
#include "daemon/recording/field_recorder.hpp"
#include "drivers/camera/camera.hpp"
#include "drivers/camera/frame_pairer.hpp"

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

namespace handgrid::daemon {

struct PipelineOptions {
  std::int64_t pairing_tolerance_us = 8333;
  // A camera is lost when its capture thread says so (the device failed or vanished) or when
  // it has delivered no frame for this long (a hung driver, a stalled stream). Its partner's
  // frames are then tracked alone until the lost camera's frames pair again.
  std::int64_t camera_lost_after_us = 250'000;
  // Stop after this many pairs of both cameras (one camera's frames tracked alone do not
  // count); 0 runs until stop().
  std::uint64_t max_pairs = 0;
  // Copies of the frames for the console's calibrate and selftest commands; may be null.
  std::shared_ptr<FrameTap> frame_tap;
};

// Recognition of the assembly steps from the tracked positions; absent when it is off.
struct RecognitionSetup {
  std::unique_ptr<const recognition::RecognitionModel> model;
  std::vector<recognition::ZoneBox> zones;
  recognition::OnlineDecoderOptions options;
};

class TrackingPipeline {
 public:
  TrackingPipeline(std::vector<std::unique_ptr<drivers::Camera>> cameras, const RigCalibration& rig,
                   const tracker::TrackerConfig& tracker_config, PipelineOptions options,
                   RecognitionSetup recognition = {},
                   std::unique_ptr<FieldRecorder> recorder = nullptr,
                   std::optional<tracker::SkinModel> skin = std::nullopt);  // none: built-in
  ~TrackingPipeline();
  TrackingPipeline(const TrackingPipeline&) = delete;
  TrackingPipeline& operator=(const TrackingPipeline&) = delete;

  void start();
  void stop();
  // True once the loop has ended on its own (finite source or max_pairs reached).
  bool finished() const { return finished_.load(); }
  // Latest snapshot. One reader thread only (the daemon's main thread).
  const PipelineSnapshot& snapshot() { return snapshots_.latest(); }
  // Each camera's state (streaming, lost, reopening), frames and drops; any thread. A camera the
  // loop counts as lost reads `lost` even while its back end says it streams.
  std::vector<drivers::CameraHealth> camera_health() const;
  // The same with each camera's name (device path), for the console's `cams`.
  std::vector<CameraReport> camera_reports() const;
  // The field recorder the console starts and stops; null when the pipeline has none.
  FieldRecorder* recorder() { return recorder_.get(); }

 private:
  struct QueuedFrame {
    drivers::CameraFrame frame;
    bool end_of_stream = false;
  };
  // What the capture thread and the tracking loop know of one camera, for each other and for
  // camera_health().
  struct CameraWatch {
    std::atomic<std::int64_t> last_frame_us{0};  // steady clock; the pipeline's start at first
    std::atomic<bool> delivered{false};          // a first frame has come
    std::atomic<bool> reported_lost{false};      // the capture thread's CaptureStatus::lost
    std::atomic<bool> lost{false};               // the loop's verdict, until a pair has it again
  };
  // Updates each watch's `lost` from the capture threads' news; logs the changes.
  void watch_cameras(std::int64_t now_us);
  // Whether the camera has failed, or has delivered nothing for `allowed_us` with no frame
  // waiting in its queue (a full-speed replay's capture thread waits for room, it is not silent).
  bool silent(std::size_t camera, std::int64_t now_us, std::int64_t allowed_us) const;
  drivers::CameraHealth watched_health(std::size_t camera) const;
  // Tracks one frame set (a pair, or one camera's frame) and publishes the snapshot.
  void track(drivers::FramePair& set, const drivers::FramePairer& pairer);
  void capture_loop(std::size_t camera_index);
  // Sleeps for `delay` in short steps; false as soon as the pipeline is stopping.
  bool wait_unless_stopping(std::chrono::milliseconds delay) const;
  void tracking_loop();
  void recognise(const tracker::TrackedHands& hands, PipelineSnapshot& snapshot);

  std::vector<std::unique_ptr<drivers::Camera>> cameras_;
  tracker::HandTracker tracker_;
  PipelineOptions options_;
  RecognitionSetup recognition_;
  std::unique_ptr<recognition::OnlineWorkflowDecoder> decoder_;
  recognition::OnlineWorkflowOutput decoded_;  // reused every frame: cleared, never shrunk
  HandRecognition recognised_[2];              // left, right: what the decoder last decided
  // One queue per camera, so that one camera running ahead can never crowd out the other's frames.
  std::vector<std::unique_ptr<FrameQueue<QueuedFrame>>> queues_;
  // Per camera, the frames the tracking loop is done with, whose buffers the capture thread
  // decodes into again: the data path allocates no images in steady state.
  std::vector<std::unique_ptr<FrameQueue<drivers::CameraFrame>>> recycled_;
  // The scale the cameras are asked to shrink by: the tracker's scale-space level, as far as
  // MJPEG decoding goes (1/8), and 1 while recording.
  int tracker_scale_denom_ = 1;
  std::unique_ptr<FieldRecorder> recorder_;
  SnapshotBuffer<PipelineSnapshot> snapshots_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> finished_{false};
  std::vector<std::unique_ptr<CameraWatch>> watches_;
  // The tracking loop's own: the images and formats of the frame set being tracked, and the
  // figures smoothed over frame sets.
  std::vector<cv::Mat> images_;
  std::vector<tracker::ImageFormat> formats_;
  std::uint64_t sets_tracked_ = 0;
  double fps_ = 0, track_us_ = 0, recognise_us_ = 0, loop_us_ = 0;
  std::chrono::steady_clock::time_point last_set_time_;
  std::vector<std::thread> capture_threads_;
  std::thread tracking_thread_;
};

}  // namespace handgrid::daemon
