// The one owner of every V4L2 ioctl: a capture device node, its formats, controls and streaming
// buffers. Errors throw V4l2Error carrying errno, so callers can tell a full USB bus (ENOSPC)
// from an unplugged camera (ENODEV, EIO) from a wrong setting (EINVAL).
#pragma once

#include <linux/videodev2.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace handgrid::drivers {

class V4l2Error : public std::runtime_error {
 public:
  V4l2Error(const std::string& what, int error_number)
      : std::runtime_error(what), error_number_(error_number) {}
  int error_number() const { return error_number_; }

 private:
  int error_number_;
};

struct FrameSizeRates {
  std::uint32_t width = 0, height = 0;
  std::vector<double> fps;  // discrete rates; empty when the driver reports none
};

struct FormatDescription {
  std::uint32_t fourcc = 0;
  std::string description;
  std::vector<FrameSizeRates> sizes;  // discrete sizes; stepwise ranges as their two ends
};

struct ControlDescription {
  std::uint32_t id = 0;
  std::string name;
  std::uint32_t type = 0;  // V4L2_CTRL_TYPE_*
  std::int64_t minimum = 0, maximum = 0, step = 0, default_value = 0;
  std::int64_t value = 0;  // current value; 0 for controls that have none (buttons)
  bool inactive = false;   // e.g. a manual value while its auto mode is on
};

struct DequeuedBuffer {
  std::uint32_t index = 0;
  const unsigned char* data = nullptr;
  std::size_t bytes_used = 0;
  std::int64_t sequence = 0;
  std::int64_t t_us = 0;
  bool monotonic_timestamp = false;   // V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC
  std::uint32_t timestamp_flags = 0;  // the V4L2_BUF_FLAG_TIMESTAMP_MASK and TSTAMP_SRC bits
  bool error = false;                 // V4L2_BUF_FLAG_ERROR: the data may be corrupt
};

// "YUYV", "MJPG": a fourcc as its four characters.
std::string fourcc_text(std::uint32_t fourcc);

class V4l2Device {
 public:
  // Opens `path` (a /dev/v4l/by-id or by-path link, a udev name or /dev/videoN) non-blocking and
  // checks that it captures video by streaming.
  explicit V4l2Device(const std::filesystem::path& path);
  ~V4l2Device();
  V4l2Device(const V4l2Device&) = delete;
  V4l2Device& operator=(const V4l2Device&) = delete;

  const std::filesystem::path& path() const { return path_; }
  int fd() const { return fd_; }
  std::string card() const;
  std::string driver() const;
  std::string bus_info() const;

  std::vector<FormatDescription> formats() const;
  std::vector<ControlDescription> controls() const;
  bool has_control(std::uint32_t id) const;
  std::int64_t control(std::uint32_t id) const;
  void set_control(std::uint32_t id, std::int64_t value);

  // VIDIOC_S_FMT; returns what the driver chose, which may differ from the request.
  v4l2_pix_format set_format(std::uint32_t fourcc, std::uint32_t width, std::uint32_t height);
  // VIDIOC_S_PARM; returns the rate the driver chose, 0 when it cannot set one.
  double set_frame_rate(double fps);

  // Requests and maps `count` buffers, queues them all and starts streaming.
  void start_streaming(unsigned count);
  void stop_streaming();
  bool streaming() const { return streaming_; }
  // One filled buffer, or false when none is ready (the device is non-blocking).
  bool dequeue(DequeuedBuffer& out);
  void requeue(std::uint32_t index);

 private:
  void ioctl_or_throw(unsigned long request, void* arg, const char* name) const;
  void release_buffers();

  std::filesystem::path path_;
  int fd_ = -1;
  v4l2_capability capability_{};
  struct Mapping {
    void* data;
    std::size_t length;
  };
  std::vector<Mapping> buffers_;
  bool streaming_ = false;
};

}  // namespace handgrid::drivers
