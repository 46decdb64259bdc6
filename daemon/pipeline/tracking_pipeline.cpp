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
// Opening a USB camera and its first frame take a moment: until a camera's first frame, the
// loop waits this long from the start before it counts the camera as lost.
constexpr std::int64_t kFirstFrameGraceUs = 2'000'000;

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
  out.one_camera = hand.one_camera;
  out.position_sigma_m = hand.position_sigma_m;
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

std::int64_t steady_now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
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
    watches_.push_back(std::make_unique<CameraWatch>());
  }
  images_.resize(cameras_.size());
  formats_.resize(cameras_.size());
}

TrackingPipeline::~TrackingPipeline() { stop(); }

void TrackingPipeline::start() {
  // A camera that never delivers counts as lost once the timeout has passed from here.
  for (auto& watch : watches_) watch->last_frame_us = steady_now_us();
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

drivers::CameraHealth TrackingPipeline::watched_health(std::size_t camera) const {
  drivers::CameraHealth health = cameras_[camera]->health();
  const CameraWatch& watch = *watches_[camera];
  if (!watch.lost || health.state == drivers::CameraState::lost ||
      health.state == drivers::CameraState::reopening) {
    return health;
  }
  // The back end still says it streams (a hung driver does), but the loop has had nothing
  // from it in time, or has not yet paired what it delivers again.
  health.state = drivers::CameraState::lost;
  const std::int64_t silent_ms = (steady_now_us() - watch.last_frame_us) / 1000;
  health.detail = silent_ms * 1000 > options_.camera_lost_after_us
                      ? "no frame for " + std::to_string(silent_ms) +
                            " ms; tracking goes on with the other camera"
                      : "delivering again; back once its frames pair";
  return health;
}

std::vector<drivers::CameraHealth> TrackingPipeline::camera_health() const {
  std::vector<drivers::CameraHealth> health;
  for (std::size_t i = 0; i < cameras_.size(); ++i) health.push_back(watched_health(i));
  return health;
}

std::vector<CameraReport> TrackingPipeline::camera_reports() const {
  std::vector<CameraReport> reports;
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    reports.push_back({cameras_[i]->name(), watched_health(i)});
  }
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
      watches_[camera_index]->last_frame_us = steady_now_us();
      watches_[camera_index]->delivered = true;
      watches_[camera_index]->reported_lost = false;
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
      // A full-speed replay waits for room in its queue: the hand-over counts as its frame time,
      // so the wait does not read as silence.
      watches_[camera_index]->last_frame_us = steady_now_us();
      frame = std::move(displaced.frame);
    } else if (status == drivers::CaptureStatus::finished) {
      queues_[camera_index]->push({{}, true}, WhenFull::wait);
      return;
    } else if (status == drivers::CaptureStatus::lost) {
      // The daemon keeps running on a lost camera: its partner's frames are tracked alone until
      // it is back, and the capture thread keeps reopening it.
      watches_[camera_index]->reported_lost = true;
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

bool TrackingPipeline::silent(std::size_t camera, std::int64_t now_us,
                              std::int64_t allowed_us) const {
  const CameraWatch& watch = *watches_[camera];
  return watch.reported_lost ||
         (now_us - watch.last_frame_us > allowed_us && queues_[camera]->empty());
}

void TrackingPipeline::watch_cameras(std::int64_t now_us) {
  for (std::size_t c = 0; c < watches_.size(); ++c) {
    CameraWatch& watch = *watches_[c];
    if (watch.lost) continue;
    const std::int64_t silent_us = now_us - watch.last_frame_us;
    const std::int64_t allowed_us =
        watch.delivered ? options_.camera_lost_after_us
                        : std::max(options_.camera_lost_after_us, kFirstFrameGraceUs);
    if (!silent(c, now_us, allowed_us)) continue;
    watch.lost = true;
    std::cerr << "handgridd: camera cam" << c << " (" << cameras_[c]->name() << ") lost ("
              << (watch.reported_lost ? "the device failed or vanished"
                                      : "no frame for " + std::to_string(silent_us / 1000) + " ms")
              << "); tracking on the other camera alone until its frames pair again" << std::endl;
  }
}

void TrackingPipeline::track(drivers::FramePair& set, const drivers::FramePairer& pairer) {
  int cameras_in_set = 0;
  for (std::size_t i = 0; i < images_.size(); ++i) {
    images_[i] = set.frames[i].image;
    formats_[i] = tracker_format(set.frames[i].format);
    cameras_in_set += images_[i].empty() ? 0 : 1;
  }
  const auto begin = std::chrono::steady_clock::now();
  const tracker::TrackedHands hands = tracker_.update(images_, formats_, set.t_us);
  const auto end = std::chrono::steady_clock::now();
  // The recording format holds pairs: one camera's frames alone are not recorded.
  if (recorder_ && cameras_in_set == 2) {
    recorder_->offer(set.t_us, set.frames[0], set.frames[1]);
  }
  for (std::size_t i = 0; i < images_.size(); ++i) {
    if (images_[i].empty()) continue;
    images_[i].release();
    recycled_[i]->push(std::move(set.frames[i]), WhenFull::drop_oldest);
    if (cameras_in_set == 2 && watches_[i]->lost) {
      watches_[i]->lost = false;
      std::cerr << "handgridd: camera cam" << i << " (" << cameras_[i]->name()
                << ") pairs again; tracking on both cameras" << std::endl;
    }
  }

  // Exponential smoothing over about 30 frame sets keeps the console figures steady.
  const double alpha = sets_tracked_ == 0 ? 1.0 : 1.0 / 30.0;
  const double period_s = std::chrono::duration<double>(end - last_set_time_).count();
  if (sets_tracked_ > 0 && period_s > 0) fps_ += alpha * (1.0 / period_s - fps_);
  track_us_ += alpha * (std::chrono::duration<double, std::micro>(end - begin).count() - track_us_);
  last_set_time_ = end;

  PipelineSnapshot& snapshot = snapshots_.next();
  snapshot.pairs_processed = ++sets_tracked_;
  snapshot.t_us = set.t_us;
  snapshot.cameras_in_set = cameras_in_set;
  snapshot.single_camera_sets = pairer.counters().singles;
  snapshot.fps = fps_;
  snapshot.track_us = track_us_;
  copy_hand(hands.left, snapshot.left);
  copy_hand(hands.right, snapshot.right);
  const auto recognise_begin = std::chrono::steady_clock::now();
  recognise(hands, snapshot);
  const auto recognise_end = std::chrono::steady_clock::now();
  recognise_us_ +=
      alpha * (std::chrono::duration<double, std::micro>(recognise_end - recognise_begin).count() -
               recognise_us_);
  loop_us_ +=
      alpha * (std::chrono::duration<double, std::micro>(recognise_end - begin).count() - loop_us_);
  snapshot.recognise_us = recognise_us_;
  snapshot.loop_us = loop_us_;
  snapshot.capture_dropped = pairer.counters().overflow_dropped;
  for (const auto& queue : queues_) snapshot.capture_dropped += queue->dropped();
  snapshot.unpaired_dropped = pairer.counters().unpaired_dropped;
  summarise_top_view(tracker_.config().grid, tracker_.cell_likelihood(), snapshot.grid);
  snapshots_.publish();
}

void TrackingPipeline::tracking_loop() {
  drivers::FramePairer pairer(options_.pairing_tolerance_us, kPairerDepth);
  last_set_time_ = std::chrono::steady_clock::now();
  bool stream_ended = false;
  while (!stopping_ && !stream_ended) {
    const std::int64_t now_us = steady_now_us();
    watch_cameras(now_us);
    // A lost camera is silent (no frame within the timeout, or its device failed), or returning:
    // delivering again, not yet paired.
    bool quiet[2] = {false, false}, returning[2] = {false, false};
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera) {
      const bool lost = watches_[camera]->lost;
      quiet[camera] = lost && silent(camera, now_us, options_.camera_lost_after_us);
      returning[camera] = lost && !quiet[camera];
    }
    // With both cameras lost, a camera delivering again cannot pair with its silent partner: it
    // is tracked alone instead, or one hiccup of both would stop tracking for good.
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera) {
      if (!returning[camera] || !quiet[1 - camera]) continue;
      watches_[camera]->lost = false;
      returning[camera] = false;
      std::cerr << "handgridd: camera cam" << camera << " (" << cameras_[camera]->name()
                << ") delivers again; tracking on it alone until cam" << 1 - camera
                << " pairs again" << std::endl;
    }
    // Take a frame from each camera the pairer holds nothing of: the side that is behind. A
    // silent camera is only looked at, never waited for, so its partner's frames keep moving; a
    // returning one is waited for, and its partner keeps a second frame, so that a returning
    // camera one frame behind in its queue meets its partner's frame of the same moment.
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera) {
      const std::size_t wanted = returning[1 - camera] ? 2 : 1;
      if (pairer.pending(camera) >= wanted) continue;
      const auto timeout = quiet[camera] ? std::chrono::milliseconds(0) : kPollTimeout;
      auto queued = queues_[camera]->pop_for(timeout);
      if (!queued) continue;
      // Once a finite source has ended its partner's frames cannot pair any more.
      if (queued->end_of_stream) {
        stream_ended = true;
        break;
      }
      pairer.push(camera, std::move(queued->frame));
    }
    bool tracked = false;
    while (auto pair = pairer.pop()) {
      track(*pair, pairer);
      tracked = true;
      if (options_.max_pairs != 0 && pairer.counters().pairs >= options_.max_pairs) {
        finished_ = true;
        return;
      }
    }
    if (tracked) continue;
    // Nothing pairs: with its partner lost, a camera's frames are tracked alone; while the
    // partner returns, all but the newest, which may still pair.
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera) {
      const std::size_t partner = 1 - camera;
      if (watches_[camera]->lost || !watches_[partner]->lost) continue;
      const std::size_t keep = returning[partner] ? 1 : 0;
      while (pairer.pending(camera) > keep) {
        auto single = pairer.pop_single(camera);
        track(*single, pairer);
      }
    }
  }
  finished_ = true;
}

}  // namespace handgrid::daemon
