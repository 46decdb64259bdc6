// The deadline starts with the capture, not with the first board seen, so a camera pointed at
// the wrong place still ends the capture with the reason instead of waiting forever.
#include "daemon/console/calibrate_capture.hpp"

#include "algorithms/calibration/corner_detection.hpp"

#include <opencv2/imgproc.hpp>

namespace handgrid::daemon {

const char* live_capture_end_text(LiveCaptureEnd end) {
  switch (end) {
    case LiveCaptureEnd::enough_views:
      return "enough views";
    case LiveCaptureEnd::timed_out:
      return "time is up";
    case LiveCaptureEnd::camera_lost:
      return "the camera was lost (check its cable; `cams` shows its state)";
    case LiveCaptureEnd::camera_finished:
      return "the camera's recording ended";
  }
  return "unknown";
}

bool frame_to_gray(const drivers::CameraFrame& frame, cv::Mat& gray) {
  switch (frame.format) {
    case drivers::PixelFormat::bgr24:
      cv::cvtColor(frame.image, gray, cv::COLOR_BGR2GRAY);
      return true;
    case drivers::PixelFormat::yuyv:
      cv::cvtColor(frame.image, gray, cv::COLOR_YUV2GRAY_YUYV);
      return true;
    case drivers::PixelFormat::yuv420:
      cv::cvtColor(frame.image, gray, cv::COLOR_YUV2GRAY_I420);
      return true;
  }
  return false;
}

LiveIntrinsicCapture::LiveIntrinsicCapture(drivers::Camera& camera,
                                           const calibration::BoardSpec& board,
                                           LiveCaptureOptions options)
    : camera_(camera),
      board_(board),
      options_(options),
      steady_(options.steady),
      deadline_(std::chrono::steady_clock::now() + options.timeout) {}

bool LiveIntrinsicCapture::enough() const {
  if (!session_ || session_->accepted_views() < options_.target_views) return false;
  if (!options_.require_coverage) return true;
  const int needed = options_.session.verdict.min_views_per_region;
  for (int region = 0; region < 9; ++region) {
    if (session_->coverage().views_in_region(region) < needed) return false;
  }
  return true;
}

std::optional<LiveCaptureEnd> LiveIntrinsicCapture::step(std::chrono::milliseconds wait) {
  if (enough()) return LiveCaptureEnd::enough_views;
  if (std::chrono::steady_clock::now() >= deadline_) return LiveCaptureEnd::timed_out;
  switch (camera_.next(frame_, wait)) {
    case drivers::CaptureStatus::frame:
      break;
    case drivers::CaptureStatus::timeout:
      return std::nullopt;
    case drivers::CaptureStatus::finished:
      return LiveCaptureEnd::camera_finished;
    case drivers::CaptureStatus::lost:
      return LiveCaptureEnd::camera_lost;
  }
  if (!frame_to_gray(frame_, gray_)) return LiveCaptureEnd::camera_lost;
  ++frames_;
  // The daemon's cameras may deliver a frame or two shrunk for the tracker before the full size
  // the capture asks for arrives: a larger frame before any view was kept starts the session
  // again at its size.
  if (session_ && session_->accepted_views() == 0 &&
      gray_.size().area() > session_->image_size().area()) {
    session_.reset();
  }
  if (!session_) session_.emplace(board_, gray_.size(), options_.session);
  if (gray_.size() != session_->image_size()) return std::nullopt;  // a mode change mid-way
  const calibration::BoardDetection detection =
      calibration::detect_board(gray_, board_, calibration::DetectionEffort::live);
  if (steady_.update(detection)) {
    const calibration::ViewOutcome outcome =
        session_->offer_detection(detection, "frame " + std::to_string(frames_));
    // A board held still is offered again and again; say so once, not every few frames.
    news_ = news_ || outcome.rejection == calibration::ViewRejection::none || !last_offered_ ||
            last_offered_->rejection != outcome.rejection;
    last_offered_ = outcome;
  }
  if (enough()) return LiveCaptureEnd::enough_views;
  return std::nullopt;
}

std::string LiveIntrinsicCapture::progress_text() const {
  int covered = 0;
  std::string missing;
  if (session_) {
    const int needed = options_.session.verdict.min_views_per_region;
    for (int region = 0; region < 9; ++region) {
      if (session_->coverage().views_in_region(region) >= needed) {
        ++covered;
      } else {
        missing += (missing.empty() ? "" : ", ") +
                   calibration::CoverageMap::region_names()[static_cast<std::size_t>(region)];
      }
    }
  }
  std::string text = "views kept " + std::to_string(kept_views()) + "/" +
                     std::to_string(options_.target_views) + ", " + std::to_string(frames_) +
                     " frames, regions covered " + std::to_string(covered) + "/9";
  if (!missing.empty()) text += "; still missing: " + missing;
  if (last_offered_ && last_offered_->rejection != calibration::ViewRejection::none) {
    text += std::string("; last view skipped: ") + view_rejection_text(last_offered_->rejection);
  }
  return text;
}

bool LiveIntrinsicCapture::take_news() {
  const bool news = news_;
  news_ = false;
  return news;
}

}  // namespace handgrid::daemon
