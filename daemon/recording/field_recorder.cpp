// The recorder's ring, its writer thread and the two bounds that stop a recording.
#include "daemon/recording/field_recorder.hpp"

#include <opencv2/imgproc.hpp>

#include <sys/statvfs.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>

namespace handgrid::daemon {
namespace {

std::string mebibytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

cv::Size picture_size(const drivers::CameraFrame& frame) {
  if (frame.format == drivers::PixelFormat::yuv420) {
    return {frame.image.cols, frame.image.rows * 2 / 3};
  }
  return frame.image.size();
}

void to_bgr(const cv::Mat& image, drivers::PixelFormat format, cv::Mat& bgr) {
  switch (format) {
    case drivers::PixelFormat::bgr24:
      bgr = image;
      return;
    case drivers::PixelFormat::yuyv:
      cv::cvtColor(image, bgr, cv::COLOR_YUV2BGR_YUYV);
      return;
    case drivers::PixelFormat::yuv420:
      cv::cvtColor(image, bgr, cv::COLOR_YUV2BGR_I420);
      return;
  }
}

// A folder name that sorts by time and is new: rec-20261213-163000, then -2, -3 ... within a
// second.
std::filesystem::path new_folder(const std::filesystem::path& directory) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stem[32];
  std::strftime(stem, sizeof stem, "rec-%Y%m%d-%H%M%S", &utc);
  std::filesystem::path folder = directory / stem;
  std::error_code ignored;
  for (int n = 2; std::filesystem::exists(folder, ignored); ++n) {
    folder = directory / (std::string(stem) + "-" + std::to_string(n));
  }
  return folder;
}

// Free bytes for an unprivileged writer on the filesystem holding `path`; errno's text when
// statvfs fails.
bool statvfs_free_bytes(const std::filesystem::path& path, std::uint64_t& bytes,
                        std::string& error) {
  struct statvfs fs {};
  if (::statvfs(path.c_str(), &fs) != 0) {
    error = "cannot check the free space of " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  bytes = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
  return true;
}

std::string floor_text(const std::filesystem::path& directory, std::uint64_t free,
                       std::uint64_t floor) {
  return mebibytes(free) + " free on the filesystem of " + directory.string() +
         ", and recording.min_free_bytes keeps " + mebibytes(floor) +
         " free (make room or record elsewhere)";
}

}  // namespace

FieldRecorder::FieldRecorder(RecordingOptions options, RigCalibration calibration, int fps)
    : options_(std::move(options)),
      calibration_(std::move(calibration)),
      fps_(fps),
      slots_(std::max<std::size_t>(1, options_.queue_pairs)) {}

FieldRecorder::~FieldRecorder() { stop(); }

bool FieldRecorder::free_bytes(const std::filesystem::path& path, std::uint64_t& bytes,
                               std::string& error) const {
  return options_.free_space ? options_.free_space(path, bytes, error)
                             : statvfs_free_bytes(path, bytes, error);
}

void FieldRecorder::join_writer() {
  if (writer_.joinable()) writer_.join();
  writer_file_.reset();
}

std::string FieldRecorder::start() {
  std::lock_guard control(control_);
  if (active_) return "already recording to " + status().folder.string() + "\n";
  if (options_.directory.empty()) {
    return "not recording: recording.directory is not set (configure a folder on a disk with "
           "room; docs/cameras.md)\n";
  }
  join_writer();
  std::error_code error;
  std::filesystem::create_directories(options_.directory, error);
  if (error) {
    return "not recording: " + options_.directory.string() +
           " cannot be created: " + error.message() + "\n";
  }
  std::uint64_t free = 0;
  std::string why;
  if (!free_bytes(options_.directory, free, why)) return "not recording: " + why + "\n";
  if (free <= options_.min_free_bytes) {
    return "not recording: only " + floor_text(options_.directory, free, options_.min_free_bytes) +
           "\n";
  }
  const std::filesystem::path folder = new_folder(options_.directory);
  formats::RecordingInfo info;
  info.fps = fps_;
  info.width = calibration_.image_width;
  info.height = calibration_.image_height;
  info.cameras.clear();
  for (std::size_t i = 0; i < calibration_.cameras.size(); ++i) {
    info.cameras.push_back("cam" + std::to_string(i));
  }
  try {
    writer_file_ =
        std::make_unique<formats::RecordingWriter>(folder, info, calibration_, options_.encoding);
  } catch (const std::exception& e) {
    return std::string("not recording: ") + e.what() + "\n";
  }
  {
    std::lock_guard lock(mutex_);
    head_ = count_ = 0;
    status_ = RecordingStatus{};
    status_.active = true;
    status_.folder = folder;
  }
  first_t_us_ = -1;
  last_pair_bytes_ = 0;
  active_ = true;
  writer_ = std::thread([this] { write_loop(); });
  return "recording to " + folder.string() + " (at most " + mebibytes(options_.max_bytes) +
         ", keeping " + mebibytes(options_.min_free_bytes) + " free)\n";
}

std::string FieldRecorder::stop() {
  std::lock_guard control(control_);
  const bool was_active = active_.exchange(false);
  ready_.notify_all();
  join_writer();
  std::lock_guard lock(mutex_);
  if (!was_active) {
    return status_.message.empty() ? "not recording\n"
                                   : "not recording (last: " + status_.message + ")\n";
  }
  status_.active = false;
  status_.message = "stopped from the console";
  return "recorded " + std::to_string(status_.pairs_written) + " frame pairs (" +
         mebibytes(status_.bytes_written) + ") to " + status_.folder.string() + "; " +
         std::to_string(status_.dropped) + " dropped, " + std::to_string(status_.skipped) +
         " skipped\n";
}

RecordingStatus FieldRecorder::status() const {
  std::lock_guard lock(mutex_);
  RecordingStatus status = status_;
  status.active = active_.load();
  return status;
}

void FieldRecorder::offer(std::int64_t t_us, const drivers::CameraFrame& cam0,
                          const drivers::CameraFrame& cam1) {
  if (!active_.load(std::memory_order_relaxed)) return;
  const cv::Size calibrated(calibration_.image_width, calibration_.image_height);
  std::size_t index = 0;
  {
    std::lock_guard lock(mutex_);
    if (picture_size(cam0) != calibrated || picture_size(cam1) != calibrated) {
      ++status_.skipped;
      return;
    }
    if (count_ == slots_.size()) {
      ++status_.dropped;
      return;
    }
    index = (head_ + count_) % slots_.size();
  }
  // The slot past the last queued one belongs to this thread until count_ covers it.
  Slot& slot = slots_[index];
  slot.t_us = t_us;
  cam0.image.copyTo(slot.images[0]);
  cam1.image.copyTo(slot.images[1]);
  slot.formats = {cam0.format, cam1.format};
  {
    std::lock_guard lock(mutex_);
    ++count_;
  }
  ready_.notify_one();
}

void FieldRecorder::write_loop() {
  while (true) {
    Slot* slot = nullptr;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return count_ > 0 || !active_; });
      if (count_ == 0) break;
      slot = &slots_[head_];
    }
    const bool written = write_pair(*slot);
    {
      // A pair counts as written only together with freeing its slot: whoever sees
      // pairs_written grow may rely on that much room in the queue.
      std::lock_guard lock(mutex_);
      head_ = (head_ + 1) % slots_.size();
      --count_;
      if (written) {
        status_.bytes_written += last_pair_bytes_;
        ++status_.pairs_written;
      }
    }
    if (!written) break;
  }
}

void FieldRecorder::finish(const std::string& message) {
  active_ = false;
  {
    std::lock_guard lock(mutex_);
    status_.active = false;
    status_.message = message;
  }
  std::cerr << "handgridd: " << message << std::endl;
}

bool FieldRecorder::write_pair(Slot& slot) {
  const RecordingStatus now = status();
  // The next pair is about as large as the last; before the first, as large as raw BGR.
  const std::uint64_t expected_bytes = last_pair_bytes_ != 0
                                           ? last_pair_bytes_
                                           : static_cast<std::uint64_t>(calibration_.image_width) *
                                                 calibration_.image_height * 3 * slot.images.size();
  if (now.bytes_written + expected_bytes > options_.max_bytes) {
    finish("recording stopped: " + now.folder.string() + " reached recording.max_bytes (" +
           mebibytes(options_.max_bytes) + ") after " + std::to_string(now.pairs_written) +
           " frame pairs");
    return false;
  }
  std::uint64_t free = 0;
  std::string why;
  if (!free_bytes(now.folder, free, why)) {
    finish("recording stopped: " + why);
    return false;
  }
  if (free < options_.min_free_bytes + expected_bytes) {
    finish("recording stopped after " + std::to_string(now.pairs_written) + " frame pairs: only " +
           floor_text(options_.directory, free, options_.min_free_bytes));
    return false;
  }
  for (std::size_t i = 0; i < slot.images.size(); ++i) {
    to_bgr(slot.images[i], slot.formats[i], bgr_[i]);
  }
  if (first_t_us_ < 0) first_t_us_ = slot.t_us;
  const std::int64_t frame = writer_file_->frames_written();
  try {
    writer_file_->write_frame(slot.t_us - first_t_us_, bgr_);
  } catch (const std::exception& e) {
    finish(std::string("recording stopped: ") + e.what());
    return false;
  }
  // The files just written, named as formats.md names them.
  char stem[32];
  std::snprintf(stem, sizeof stem, "%06lld%s", static_cast<long long>(frame),
                options_.encoding == formats::ImageEncoding::png ? ".png" : ".jpg");
  std::uint64_t pair_bytes = 0;
  for (std::size_t i = 0; i < slot.images.size(); ++i) {
    std::error_code ignored;
    const auto size =
        std::filesystem::file_size(now.folder / ("cam" + std::to_string(i)) / stem, ignored);
    if (size != static_cast<std::uintmax_t>(-1)) pair_bytes += size;
  }
  last_pair_bytes_ = pair_bytes;
  return true;
}

}  // namespace handgrid::daemon
