// Intrinsic calibration views taken from a live camera: every frame is searched for the board,
// and a view is offered to the session once the board has been held still; the capture ends
// when enough views cover the image, or at a deadline. Shared by `handgrid calibrate intrinsics
// --device` and the serial console's `calibrate` command.
#pragma once

#include "algorithms/calibration/intrinsic_session.hpp"
#include "algorithms/calibration/steady_board.hpp"
#include "drivers/camera/camera.hpp"

#include <chrono>
#include <optional>
#include <string>

namespace handgrid::daemon {

struct LiveCaptureOptions {
  int target_views = 15;
  // Keep going past target_views until every region of the image holds the verdict's minimum
  // of views; the deadline still ends the capture.
  bool require_coverage = true;
  std::chrono::milliseconds timeout{std::chrono::minutes(3)};
  calibration::SteadyLimits steady;
  calibration::IntrinsicSessionOptions session;
};

enum class LiveCaptureEnd { enough_views, timed_out, camera_lost, camera_finished };

const char* live_capture_end_text(LiveCaptureEnd end);

// A camera's frame as 8-bit grey; false for a pixel format it cannot convert.
bool frame_to_gray(const drivers::CameraFrame& frame, cv::Mat& gray);

class LiveIntrinsicCapture {
 public:
  // The camera must be started; it is read, never stopped, here.
  LiveIntrinsicCapture(drivers::Camera& camera, const calibration::BoardSpec& board,
                       LiveCaptureOptions options);

  // Reads one frame (waiting up to `wait`) and handles it. Empty while the capture goes on.
  std::optional<LiveCaptureEnd> step(std::chrono::milliseconds wait);

  // "views kept 7/15, 120 frames, regions covered 6/9; still missing: bottom left" and, when the
  // last offered view was skipped, why.
  std::string progress_text() const;
  // True when a view was kept, or skipped for a new reason, since the last call: worth printing.
  bool take_news();

  int frames() const { return frames_; }
  int kept_views() const { return session_ ? session_->accepted_views() : 0; }
  // The session once a first frame has fixed the image size.
  const calibration::IntrinsicSession* session() const { return session_ ? &*session_ : nullptr; }

 private:
  bool enough() const;

  drivers::Camera& camera_;
  calibration::BoardSpec board_;
  LiveCaptureOptions options_;
  calibration::SteadyBoard steady_;
  std::optional<calibration::IntrinsicSession> session_;
  std::optional<calibration::ViewOutcome> last_offered_;
  drivers::CameraFrame frame_;
  cv::Mat gray_;
  std::chrono::steady_clock::time_point deadline_;
  int frames_ = 0;
  bool news_ = false;
};

}  // namespace handgrid::daemon
