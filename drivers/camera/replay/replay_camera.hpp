// Plays one camera of a handgrid-recording/1 directory as if it were live.
#pragma once

#include "drivers/camera/camera.hpp"
#include "drivers/camera/mjpeg/mjpeg_decoder.hpp"
#include "formats/recording.hpp"

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace handgrid::drivers {

struct ReplayOptions {
  bool loop = true;            // restart at the first frame after the last
  bool recorded_speed = true;  // false: deliver frames as fast as the reader asks for them
  // Deliver what the recording holds without converting it: a JPEG frame decoded straight into
  // I420 (shrunk while decoding when request_scale asks), a PNG frame as its BGR; read into
  // buffers reused frame after frame. False: every frame as full-size BGR.
  bool native = false;
};

// Cameras of one recording share a start instant so that their paced frames stay paired.
class ReplayClock {
 public:
  ReplayClock();
  std::chrono::steady_clock::time_point start() const { return start_; }

 private:
  std::chrono::steady_clock::time_point start_;
};

class ReplayCamera : public Camera {
 public:
  ReplayCamera(std::shared_ptr<const formats::RecordingReader> recording, std::size_t camera_index,
               ReplayOptions options, std::shared_ptr<const ReplayClock> clock);

  std::string name() const override;
  void start() override;
  void stop() override;
  CaptureStatus next(CameraFrame& out, std::chrono::milliseconds timeout) override;
  bool is_live() const override { return options_.recorded_speed; }
  void request_scale(int scale_denom) override;
  // Streaming between start() and stop(), with the frames delivered so far and, at the recorded
  // rate, those skipped because the reader was too slow for them.
  CameraHealth health() const override;

 private:
  struct ImageFile {
    std::string path;
    bool jpeg = false;
  };
  void read_native(const ImageFile& file, CameraFrame& out);
  // False when a recording played once has no frame left; a looping one starts its next pass.
  bool wrap_at_end();
  // Microseconds from the replay's start at which the frame at `position` is captured.
  std::int64_t stream_time_us(std::size_t position) const;
  void skip_overdue_frames();

  std::shared_ptr<const formats::RecordingReader> recording_;
  std::size_t camera_index_;
  ReplayOptions options_;
  std::shared_ptr<const ReplayClock> clock_;
  std::size_t position_ = 0;         // index into the recording's frames
  std::int64_t loop_offset_us_ = 0;  // added to t_us on every pass after the first
  std::int64_t sequence_ = 0;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> delivered_{0};
  std::atomic<std::uint64_t> skipped_{0};  // overdue at the recorded rate: never delivered
  // Native delivery: every frame's image file, a byte buffer as large as the largest, and the
  // JPEG decoder with the scale it was asked for.
  std::vector<ImageFile> files_;
  std::vector<unsigned char> bytes_;
  MjpegDecoder decoder_;
  int scale_denom_ = 1;
};

}  // namespace handgrid::drivers
