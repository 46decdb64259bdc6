// Threads of the data path and the per-pair tracking step.
#include "daemon/pipeline/tracking_pipeline.hpp"

#include "daemon/pipeline/grid_top_view.hpp"
#include "drivers/camera/frame_pairer.hpp"
#include "drivers/camera/reopen_backoff.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

namespace handgrid::daemon {
namespace {

// Two frames per camera in flight are enough to pair across small timing differences; more would
// only add latency.
constexpr std::size_t kFramesInFlight = 2;
// Frames of one camera that can be anywhere at once: being captured, queued, held by the
// pairer, being tracked.
constexpr std::size_t kPairerDepth = 4;
constexpr std::size_t kRecycledFrames = 1 + kFramesInFlight + kPairerDepth + 1;
constexpr auto kPollTimeout = std::chrono::milliseconds(100);

void take_decisions(const recognition::OnlineDecoding& decoded, HandRecognition& out) {
  if (!decoded.frames.empty()) {
    out.decided = true;
    out.action = decoded.frames.back().action;
    out.confidence = decoded.frames.back().confidence;
  }
  for (const auto& step : decoded.steps) {
    ++out.steps_completed;
    out.last_step = step.action;
    // Decoded frames are frame pairs of the 60 Hz stream the model was trained on.
    out.last_step_duration_s = static_cast<double>(step.end_frame - step.start_frame) / 60.0;
  }
}

void copy_hand(const tracker::HandEstimate& hand, HandSnapshot& out) {
  out.valid = hand.valid;
  for (int i = 0; i < 3; ++i) {
    out.position_m[i] = hand.position_m[i];
    out.velocity_m_s[i] = hand.velocity_m_s[i];
  }
}

tracker::ImageFormat tracker_format(drivers::PixelFormat format) {
  switch (format) {
    case drivers::PixelFormat::bgr24:
      return tracker::ImageFormat::bgr;
    case drivers::PixelFormat::yuyv:
      return tracker::ImageFormat::yuyv;
    case drivers::PixelFormat::yuv420:
      return tracker::ImageFormat::i420;
  }
  return tracker::ImageFormat::bgr;
}

}  // namespace

TrackingPipeline::TrackingPipeline(std::vector<std::unique_ptr<drivers::Camera>> cameras,
                                   const RigCalibration& rig,
                                   const tracker::TrackerConfig& tracker_config,
                                   PipelineOptions options, RecognitionSetup recognition,
                                   std::unique_ptr<FieldRecorder> recorder,
                                   std::optional<tracker::SkinModel> skin)
    : cameras_(std::move(cameras)),
      tracker_(rig, tracker_config, skin ? std::move(*skin) : tracker::SkinModel::default_model()),
      options_(options),
      recognition_(std::move(recognition)),
      tracker_scale_denom_(1 << std::clamp(tracker_config.scale_level, 0, 3)),
      recorder_(std::move(recorder)) {
  if (recognition_.model) {
    decoder_ = std::make_unique<recognition::OnlineWorkflowDecoder>(
        *recognition_.model, recognition_.zones, recognition_.options);
    // A push decides at most the frames of the decoder's latency at once; room for them now
    // keeps the frame loop from growing these vectors later.
    const auto decided = static_cast<std::size_t>(decoder_->latency_frames()) + 1;
    for (auto* decoding : {&decoded_.left, &decoded_.right}) {
      decoding->frames.reserve(decided);
      decoding->steps.reserve(decided);
    }
  }
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    queues_.push_back(std::make_unique<FrameQueue<QueuedFrame>>(kFramesInFlight));
    recycled_.push_back(std::make_unique<FrameQueue<drivers::CameraFrame>>(kRecycledFrames));
  }
}

TrackingPipeline::~TrackingPipeline() { stop(); }

void TrackingPipeline::start() {
  for (auto& camera : cameras_) camera->start();
  tracking_thread_ = std::thread([this] { tracking_loop(); });
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    capture_threads_.emplace_back([this, i] { capture_loop(i); });
  }
}

void TrackingPipeline::stop() {
  stopping_ = true;
  for (auto& queue : queues_) queue->close();
  for (auto& thread : capture_threads_) {
    if (thread.joinable()) thread.join();
  }
  capture_threads_.clear();
  if (tracking_thread_.joinable()) tracking_thread_.join();
  for (auto& camera : cameras_) camera->stop();
}

std::vector<drivers::CameraHealth> TrackingPipeline::camera_health() const {
  std::vector<drivers::CameraHealth> health;
  for (const auto& camera : cameras_) health.push_back(camera->health());
  return health;
}

std::vector<CameraReport> TrackingPipeline::camera_reports() const {
  std::vector<CameraReport> reports;
  for (const auto& camera : cameras_) reports.push_back({camera->name(), camera->health()});
  return reports;
}

bool TrackingPipeline::wait_unless_stopping(std::chrono::milliseconds delay) const {
  const auto until = std::chrono::steady_clock::now() + delay;
  while (!stopping_ && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::min(kPollTimeout, delay));
  }
  return !stopping_;
}

void TrackingPipeline::capture_loop(std::size_t camera_index) {
  drivers::Camera& camera = *cameras_[camera_index];
  const WhenFull when_full = camera.is_live() ? WhenFull::drop_oldest : WhenFull::wait;
  drivers::ReopenBackoff backoff;
  bool lost = false;
  drivers::CameraFrame frame;
  int scale_denom = 0;
  bool primed = false;
  while (!stopping_) {
    const bool full_size = (recorder_ && recorder_->wants_full_size()) ||
                           (options_.frame_tap && options_.frame_tap->watched(camera_index));
    const int wanted = full_size ? 1 : tracker_scale_denom_;
    if (wanted != scale_denom) camera.request_scale(scale_denom = wanted);
    if (frame.image.empty()) {
      if (auto reused = recycled_[camera_index]->pop_for(std::chrono::milliseconds(0))) {
        frame = std::move(*reused);
      }
    }
    const auto status = camera.next(frame, kPollTimeout);
    if (status == drivers::CaptureStatus::frame) {
      if (lost) {
        std::cerr << "handgridd: camera " << camera.name() << " is back: " << camera.health().detail
                  << std::endl;
        lost = false;
        backoff.reset();
      }
      if (!primed) {
        // As many frames as can be in flight at once, made now: later frames are decoded into
        // these, whatever the timing of the threads.
        for (std::size_t k = 1; k < kRecycledFrames; ++k) {
          recycled_[camera_index]->push({frame.image.clone(), frame.format, 0, 0},
                                        WhenFull::drop_oldest);
        }
        primed = true;
      }
      if (options_.frame_tap) options_.frame_tap->publish(camera_index, frame);
      // A frame the full queue dropped comes back, to be decoded into again.
      QueuedFrame displaced;
      if (!queues_[camera_index]->push({std::move(frame), false}, when_full, &displaced)) return;
      frame = std::move(displaced.frame);
    } else if (status == drivers::CaptureStatus::finished) {
      queues_[camera_index]->push({{}, true}, WhenFull::wait);
      return;
    } else if (status == drivers::CaptureStatus::lost) {
      // The daemon keeps running on a lost camera: its partner's frames find no pairs until it
      // is back, and the capture thread keeps reopening it.
      if (!lost) {
        std::cerr << "handgridd: camera " << camera.name() << " lost (" << camera.health().detail
                  << "); reopening with back-off" << std::endl;
        lost = true;
      }
      if (!wait_unless_stopping(backoff.next_delay())) return;
      camera.start();
    }
  }
}

void TrackingPipeline::recognise(const tracker::TrackedHands& hands, PipelineSnapshot& snapshot) {
  if (decoder_) {
    for (auto* decoding : {&decoded_.left, &decoded_.right}) {
      decoding->frames.clear();
      decoding->steps.clear();
    }
    const auto position = [](const tracker::HandEstimate& h) {
      return h.valid ? std::optional<cv::Vec3d>(h.position_m) : std::nullopt;
    };
    decoder_->push(position(hands.left), position(hands.right), decoded_);
    take_decisions(decoded_.left, recognised_[0]);
    take_decisions(decoded_.right, recognised_[1]);
  }
  snapshot.left.recognition = recognised_[0];
  snapshot.right.recognition = recognised_[1];
}

void TrackingPipeline::tracking_loop() {
  drivers::FramePairer pairer(options_.pairing_tolerance_us, kPairerDepth);
  std::vector<cv::Mat> images(cameras_.size());
  std::vector<tracker::ImageFormat> formats(cameras_.size());
  std::uint64_t pairs = 0;
  double fps = 0, track_us = 0, recognise_us = 0, loop_us = 0;
  auto last_pair_time = std::chrono::steady_clock::now();
  bool stream_ended = false;
  while (!stopping_ && !stream_ended) {
    // Take a frame from each camera the pairer holds nothing of: the side that is behind.
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera) {
      if (pairer.pending(camera) > 0) continue;
      auto queued = queues_[camera]->pop_for(kPollTimeout);
      if (!queued) continue;
      // Once a finite source has ended its partner's frames cannot pair any more.
      if (queued->end_of_stream) {
        stream_ended = true;
        break;
      }
      pairer.push(camera, std::move(queued->frame));
    }
    while (auto pair = pairer.pop()) {
      for (std::size_t i = 0; i < images.size(); ++i) {
        images[i] = pair->frames[i].image;
        formats[i] = tracker_format(pair->frames[i].format);
      }
      const auto begin = std::chrono::steady_clock::now();
      const tracker::TrackedHands hands = tracker_.update(images, formats, pair->t_us);
      const auto end = std::chrono::steady_clock::now();
      if (recorder_) recorder_->offer(pair->t_us, pair->frames[0], pair->frames[1]);
      for (std::size_t i = 0; i < images.size(); ++i) {
        images[i].release();
        recycled_[i]->push(std::move(pair->frames[i]), WhenFull::drop_oldest);
      }

      // Exponential smoothing over about 30 pairs keeps the console figures steady.
      const double alpha = pairs == 0 ? 1.0 : 1.0 / 30.0;
      const double period_s = std::chrono::duration<double>(end - last_pair_time).count();
      if (pairs > 0 && period_s > 0) fps += alpha * (1.0 / period_s - fps);
      track_us +=
          alpha * (std::chrono::duration<double, std::micro>(end - begin).count() - track_us);
      last_pair_time = end;

      PipelineSnapshot& snapshot = snapshots_.next();
      snapshot.pairs_processed = ++pairs;
      snapshot.t_us = pair->t_us;
      snapshot.fps = fps;
      snapshot.track_us = track_us;
      copy_hand(hands.left, snapshot.left);
      copy_hand(hands.right, snapshot.right);
      const auto recognise_begin = std::chrono::steady_clock::now();
      recognise(hands, snapshot);
      const auto recognise_end = std::chrono::steady_clock::now();
      recognise_us +=
          alpha *
          (std::chrono::duration<double, std::micro>(recognise_end - recognise_begin).count() -
           recognise_us);
      loop_us += alpha * (std::chrono::duration<double, std::micro>(recognise_end - begin).count() -
                          loop_us);
      snapshot.recognise_us = recognise_us;
      snapshot.loop_us = loop_us;
      snapshot.capture_dropped = pairer.counters().overflow_dropped;
      for (const auto& queue : queues_) snapshot.capture_dropped += queue->dropped();
      snapshot.unpaired_dropped = pairer.counters().unpaired_dropped;
      summarise_top_view(tracker_.config().grid, tracker_.cell_likelihood(), snapshot.grid);
      snapshots_.publish();
      if (options_.max_pairs != 0 && pairs >= options_.max_pairs) {
        finished_ = true;
        return;
      }
    }
  }
  finished_ = true;
}

}  // namespace handgrid::daemon
