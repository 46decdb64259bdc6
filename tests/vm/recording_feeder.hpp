// Plays a simulated recording into a v4l2loopback camera at the recording's frame rate, so that
// capture code in the VM reads a "real" camera node showing the simulated workbench.
#pragma once

#include "formats/recording.hpp"

#include <atomic>
#include <cstddef>
#include <limits>
#include <thread>
#include <vector>

namespace handgrid::vm {

// One camera's first max_frames frames of a recording as packed YUYV 4:2:2 (what a UVC camera
// delivers, BT.601 limited range), scaled to width x height.
std::vector<std::vector<unsigned char>> recording_as_yuyv(
    const formats::RecordingReader& recording, std::size_t camera, int width, int height,
    std::size_t max_frames = std::numeric_limits<std::size_t>::max());

using EncodedFrames = std::vector<std::vector<unsigned char>>;

// Writes the frames once, in order, paced at fps: v4l2loopback hands readers the very memory the
// writer fills, so an unpaced writer would overwrite frames while they are read.
class RecordingFeeder {
 public:
  RecordingFeeder(int fd, const EncodedFrames& frames, int fps);
  // Several cameras fed by one thread, frame k to every fd before the pause: their frames carry
  // the same moment, as two synchronised cameras' would.
  RecordingFeeder(std::vector<int> fds, std::vector<const EncodedFrames*> frames, int fps);
  ~RecordingFeeder();
  RecordingFeeder(const RecordingFeeder&) = delete;
  RecordingFeeder& operator=(const RecordingFeeder&) = delete;

  bool failed() const { return failed_; }
  std::size_t written() const { return written_; }

 private:
  void run();

  std::vector<int> fds_;
  std::vector<const EncodedFrames*> frames_;
  int fps_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::atomic<std::size_t> written_{0};
  std::thread thread_;
};

}  // namespace handgrid::vm
