// V4L2 ioctls with EINTR retry, errno-carrying errors and the enumeration the console lists.
#include "drivers/camera/v4l2/v4l2_device.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace handgrid::drivers {
namespace {

int retrying_ioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r;
}

std::string text_of(const __u8* field, std::size_t size) {
  const char* chars = reinterpret_cast<const char*>(field);
  return std::string(chars, ::strnlen(chars, size));
}

double fps_of(const v4l2_fract& interval) {
  return interval.numerator == 0 ? 0.0
                                 : static_cast<double>(interval.denominator) / interval.numerator;
}

}  // namespace

std::string fourcc_text(std::uint32_t fourcc) {
  std::string text(4, ' ');
  for (int i = 0; i < 4; ++i) text[i] = static_cast<char>((fourcc >> (8 * i)) & 0xff);
  return text;
}

V4l2Device::V4l2Device(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    throw V4l2Error(path.string() + ": cannot open (" + std::strerror(e) +
                        "); check the camera is plugged in and the path in cameras.v4l2",
                    e);
  }
  if (retrying_ioctl(fd_, VIDIOC_QUERYCAP, &capability_) < 0) {
    const int e = errno;
    ::close(fd_);
    throw V4l2Error(
        path.string() + ": not a V4L2 device (VIDIOC_QUERYCAP: " + std::strerror(e) + ")", e);
  }
  const std::uint32_t caps = (capability_.capabilities & V4L2_CAP_DEVICE_CAPS)
                                 ? capability_.device_caps
                                 : capability_.capabilities;
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE) || !(caps & V4L2_CAP_STREAMING)) {
    ::close(fd_);
    // A UVC camera has a second node for metadata; that one cannot capture images.
    throw V4l2Error(path.string() + " (" + text_of(capability_.card, sizeof capability_.card) +
                        ") does not capture video by streaming; pick the camera's other "
                        "/dev/video node",
                    EINVAL);
  }
}

V4l2Device::~V4l2Device() {
  release_buffers();
  ::close(fd_);
}

void V4l2Device::ioctl_or_throw(unsigned long request, void* arg, const char* name) const {
  if (retrying_ioctl(fd_, request, arg) < 0) {
    const int e = errno;
    throw V4l2Error(path_.string() + ": " + name + ": " + std::strerror(e), e);
  }
}

std::string V4l2Device::card() const { return text_of(capability_.card, sizeof capability_.card); }
std::string V4l2Device::driver() const {
  return text_of(capability_.driver, sizeof capability_.driver);
}
std::string V4l2Device::bus_info() const {
  return text_of(capability_.bus_info, sizeof capability_.bus_info);
}

std::vector<FormatDescription> V4l2Device::formats() const {
  std::vector<FormatDescription> out;
  for (std::uint32_t i = 0;; ++i) {
    v4l2_fmtdesc desc{};
    desc.index = i;
    desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (retrying_ioctl(fd_, VIDIOC_ENUM_FMT, &desc) < 0) break;
    FormatDescription format;
    format.fourcc = desc.pixelformat;
    format.description = text_of(desc.description, sizeof desc.description);
    for (std::uint32_t s = 0;; ++s) {
      v4l2_frmsizeenum size{};
      size.index = s;
      size.pixel_format = desc.pixelformat;
      if (retrying_ioctl(fd_, VIDIOC_ENUM_FRAMESIZES, &size) < 0) break;
      std::vector<FrameSizeRates> found;
      if (size.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
        found.push_back({size.discrete.width, size.discrete.height, {}});
      } else {
        found.push_back({size.stepwise.min_width, size.stepwise.min_height, {}});
        found.push_back({size.stepwise.max_width, size.stepwise.max_height, {}});
      }
      for (FrameSizeRates& fs : found) {
        for (std::uint32_t r = 0;; ++r) {
          v4l2_frmivalenum interval{};
          interval.index = r;
          interval.pixel_format = desc.pixelformat;
          interval.width = fs.width;
          interval.height = fs.height;
          if (retrying_ioctl(fd_, VIDIOC_ENUM_FRAMEINTERVALS, &interval) < 0) break;
          if (interval.type == V4L2_FRMIVAL_TYPE_DISCRETE) {
            fs.fps.push_back(fps_of(interval.discrete));
          } else {
            fs.fps.push_back(fps_of(interval.stepwise.max));
            fs.fps.push_back(fps_of(interval.stepwise.min));
            break;
          }
        }
        format.sizes.push_back(std::move(fs));
      }
      if (size.type != V4L2_FRMSIZE_TYPE_DISCRETE) break;
    }
    out.push_back(std::move(format));
  }
  return out;
}

std::vector<ControlDescription> V4l2Device::controls() const {
  std::vector<ControlDescription> out;
  v4l2_queryctrl query{};
  query.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (retrying_ioctl(fd_, VIDIOC_QUERYCTRL, &query) == 0) {
    const bool listed =
        !(query.flags & V4L2_CTRL_FLAG_DISABLED) && query.type != V4L2_CTRL_TYPE_CTRL_CLASS;
    if (listed) {
      ControlDescription c;
      c.id = query.id;
      c.name = text_of(query.name, sizeof query.name);
      c.type = query.type;
      c.minimum = query.minimum;
      c.maximum = query.maximum;
      c.step = query.step;
      c.default_value = query.default_value;
      c.inactive = query.flags & V4L2_CTRL_FLAG_INACTIVE;
      const bool has_value =
          query.type == V4L2_CTRL_TYPE_INTEGER || query.type == V4L2_CTRL_TYPE_BOOLEAN ||
          query.type == V4L2_CTRL_TYPE_MENU || query.type == V4L2_CTRL_TYPE_INTEGER_MENU;
      if (has_value && !(query.flags & V4L2_CTRL_FLAG_WRITE_ONLY)) {
        v4l2_control value{};
        value.id = query.id;
        if (retrying_ioctl(fd_, VIDIOC_G_CTRL, &value) == 0) c.value = value.value;
      }
      out.push_back(std::move(c));
    }
    query.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
  return out;
}

bool V4l2Device::has_control(std::uint32_t id) const {
  v4l2_queryctrl query{};
  query.id = id;
  return retrying_ioctl(fd_, VIDIOC_QUERYCTRL, &query) == 0 &&
         !(query.flags & V4L2_CTRL_FLAG_DISABLED);
}

std::int64_t V4l2Device::control(std::uint32_t id) const {
  v4l2_control value{};
  value.id = id;
  ioctl_or_throw(VIDIOC_G_CTRL, &value, "VIDIOC_G_CTRL");
  return value.value;
}

void V4l2Device::set_control(std::uint32_t id, std::int64_t value) {
  v4l2_control c{};
  c.id = id;
  c.value = static_cast<std::int32_t>(value);
  ioctl_or_throw(VIDIOC_S_CTRL, &c, "VIDIOC_S_CTRL");
}

v4l2_pix_format V4l2Device::set_format(std::uint32_t fourcc, std::uint32_t width,
                                       std::uint32_t height) {
  v4l2_format format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  format.fmt.pix.width = width;
  format.fmt.pix.height = height;
  format.fmt.pix.pixelformat = fourcc;
  format.fmt.pix.field = V4L2_FIELD_NONE;
  ioctl_or_throw(VIDIOC_S_FMT, &format, "VIDIOC_S_FMT");
  return format.fmt.pix;
}

double V4l2Device::set_frame_rate(double fps) {
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (retrying_ioctl(fd_, VIDIOC_G_PARM, &parm) < 0 ||
      !(parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME)) {
    return 0;
  }
  parm.parm.capture.timeperframe.numerator = 1000;
  parm.parm.capture.timeperframe.denominator = static_cast<std::uint32_t>(fps * 1000 + 0.5);
  ioctl_or_throw(VIDIOC_S_PARM, &parm, "VIDIOC_S_PARM");
  return fps_of(parm.parm.capture.timeperframe);
}

void V4l2Device::start_streaming(unsigned count) {
  v4l2_requestbuffers request{};
  request.count = count;
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  ioctl_or_throw(VIDIOC_REQBUFS, &request, "VIDIOC_REQBUFS");
  if (request.count == 0) {
    throw V4l2Error(path_.string() + ": the driver granted no streaming buffers", ENOMEM);
  }
  try {
    for (std::uint32_t i = 0; i < request.count; ++i) {
      v4l2_buffer buf{};
      buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      buf.memory = V4L2_MEMORY_MMAP;
      buf.index = i;
      ioctl_or_throw(VIDIOC_QUERYBUF, &buf, "VIDIOC_QUERYBUF");
      void* data =
          ::mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buf.m.offset);
      if (data == MAP_FAILED) {
        const int e = errno;
        throw V4l2Error(path_.string() + ": mmap: " + std::strerror(e), e);
      }
      buffers_.push_back({data, buf.length});
    }
    for (std::uint32_t i = 0; i < buffers_.size(); ++i) requeue(i);
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    ioctl_or_throw(VIDIOC_STREAMON, &type, "VIDIOC_STREAMON");
    streaming_ = true;
  } catch (...) {
    release_buffers();
    throw;
  }
}

void V4l2Device::stop_streaming() { release_buffers(); }

void V4l2Device::release_buffers() {
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    retrying_ioctl(fd_, VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (const Mapping& m : buffers_) ::munmap(m.data, m.length);
  if (!buffers_.empty()) {
    buffers_.clear();
    // Freeing the buffers lets the next S_FMT change the size; errors here change nothing.
    v4l2_requestbuffers request{};
    request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    request.memory = V4L2_MEMORY_MMAP;
    retrying_ioctl(fd_, VIDIOC_REQBUFS, &request);
  }
}

bool V4l2Device::dequeue(DequeuedBuffer& out) {
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  if (retrying_ioctl(fd_, VIDIOC_DQBUF, &buf) < 0) {
    if (errno == EAGAIN) return false;
    const int e = errno;
    throw V4l2Error(path_.string() + ": VIDIOC_DQBUF: " + std::strerror(e), e);
  }
  out.index = buf.index;
  out.data = static_cast<const unsigned char*>(buffers_.at(buf.index).data);
  out.bytes_used = buf.bytesused;
  out.sequence = buf.sequence;
  out.t_us = static_cast<std::int64_t>(buf.timestamp.tv_sec) * 1'000'000 + buf.timestamp.tv_usec;
  out.monotonic_timestamp =
      (buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
  out.timestamp_flags = buf.flags & (V4L2_BUF_FLAG_TIMESTAMP_MASK | V4L2_BUF_FLAG_TSTAMP_SRC_MASK);
  out.error = buf.flags & V4L2_BUF_FLAG_ERROR;
  return true;
}

void V4l2Device::requeue(std::uint32_t index) {
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  buf.index = index;
  ioctl_or_throw(VIDIOC_QBUF, &buf, "VIDIOC_QBUF");
}

}  // namespace handgrid::drivers
