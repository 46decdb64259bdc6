// Field recording: both camera streams written as a handgrid-recording/1 directory while the
// daemon runs, started and stopped from the console. The tracking loop only copies a frame pair
// into a free slot of a small ring and goes on; a thread of its own converts and writes, and
// stops the recording before it exceeds its size bound or the filesystem's free-space floor.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "drivers/camera/camera.hpp"
#include "formats/recording.hpp"

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace handgrid::daemon {

struct RecordingOptions {
  std::filesystem::path directory;            // each recording is a new folder in here; empty: none
  std::uint64_t max_bytes = 4ull << 30;       // images of one recording, at most
  std::uint64_t min_free_bytes = 1ull << 30;  // free space the filesystem always keeps
  formats::ImageEncoding encoding = formats::ImageEncoding::jpeg;
  std::size_t queue_pairs = 8;  // pairs waiting to be written; more are dropped and counted
  // Free bytes on the filesystem holding a path, or false with the reason; empty: statvfs.
  // Tests replace it to run a disk full.
  std::function<bool(const std::filesystem::path&, std::uint64_t& bytes, std::string& error)>
      free_space;
};

struct RecordingStatus {
  bool active = false;
  std::filesystem::path folder;     // the current or last recording
  std::uint64_t pairs_written = 0;  // of the current or last recording
  std::uint64_t bytes_written = 0;
  std::uint64_t dropped = 0;  // pairs the writer had no room for
  std::uint64_t skipped = 0;  // pairs not at the calibrated size (cameras switching scale)
  std::string message;        // why the last recording ended, or what failed
};

class FieldRecorder {
 public:
  // `calibration` and `fps` describe the cameras; recordings are written at the calibrated size.
  FieldRecorder(RecordingOptions options, RigCalibration calibration, int fps);
  ~FieldRecorder();
  FieldRecorder(const FieldRecorder&) = delete;
  FieldRecorder& operator=(const FieldRecorder&) = delete;

  // Console side. start() opens a new folder <directory>/rec-<UTC time> and returns what it did
  // or why it could not; stop() waits for the queued pairs to be written and reports the total.
  std::string start();
  std::string stop();
  RecordingStatus status() const;

  // Tracking loop side; never waits for the disk. While recording the cameras must deliver the
  // calibrated size, so that the recording replays like any other.
  bool wants_full_size() const { return active_.load(std::memory_order_relaxed); }
  void offer(std::int64_t t_us, const drivers::CameraFrame& cam0, const drivers::CameraFrame& cam1);

 private:
  struct Slot {
    std::int64_t t_us = 0;
    std::array<cv::Mat, 2> images;
    std::array<drivers::PixelFormat, 2> formats{};
  };
  void write_loop();
  // Writes one pair unless a bound stops the recording; false when it stopped.
  bool write_pair(Slot& slot);
  void finish(const std::string& message);
  void join_writer();
  bool free_bytes(const std::filesystem::path& path, std::uint64_t& bytes,
                  std::string& error) const;

  const RecordingOptions options_;
  const RigCalibration calibration_;
  const int fps_;

  std::atomic<bool> active_{false};
  std::vector<Slot> slots_;  // a ring: count_ pairs from head_, filled by offer()
  std::size_t head_ = 0, count_ = 0;
  mutable std::mutex mutex_;  // ring indices, status_
  std::condition_variable ready_;
  RecordingStatus status_;

  std::mutex control_;  // start() and stop()
  std::thread writer_;
  std::unique_ptr<formats::RecordingWriter> writer_file_;
  std::int64_t first_t_us_ = -1;
  std::uint64_t last_pair_bytes_ = 0;
  std::vector<cv::Mat> bgr_ = std::vector<cv::Mat>(2);
};

}  // namespace handgrid::daemon
