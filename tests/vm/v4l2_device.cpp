#include "tests/vm/v4l2_device.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>

namespace handgrid::vm {

int xioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r;
}

std::vector<std::string> video_nodes_of_driver(const std::string& driver) {
  std::vector<std::pair<int, std::string>> found;
  const std::regex video_node("video([0-9]+)");
  for (const auto& entry : std::filesystem::directory_iterator("/dev")) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, m, video_node)) continue;
    UniqueFd fd(::open(entry.path().c_str(), O_RDWR | O_NONBLOCK));
    v4l2_capability cap{};
    if (!fd.valid() || xioctl(fd.get(), VIDIOC_QUERYCAP, &cap) < 0) continue;
    if (driver == reinterpret_cast<const char*>(cap.driver)) {
      found.emplace_back(std::stoi(m[1]), entry.path().string());
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> nodes;
  for (auto& [number, path] : found) nodes.push_back(std::move(path));
  return nodes;
}

std::string video_node_of_card(const std::string& card) {
  const std::regex video_node("video([0-9]+)");
  for (const auto& entry : std::filesystem::directory_iterator("/dev")) {
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, video_node)) continue;
    UniqueFd fd(::open(entry.path().c_str(), O_RDWR | O_NONBLOCK));
    v4l2_capability cap{};
    if (!fd.valid() || xioctl(fd.get(), VIDIOC_QUERYCAP, &cap) < 0) continue;
    if (card == reinterpret_cast<const char*>(cap.card)) return entry.path().string();
  }
  return "";
}

MappedBuffers::MappedBuffers(int fd, v4l2_buf_type type, unsigned count) {
  v4l2_requestbuffers request{};
  request.count = count;
  request.type = type;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd, VIDIOC_REQBUFS, &request) < 0) return;
  for (unsigned i = 0; i < request.count; ++i) {
    v4l2_buffer buf{};
    buf.type = type;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    if (xioctl(fd, VIDIOC_QUERYBUF, &buf) < 0) break;
    void* data = ::mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, buf.m.offset);
    if (data == MAP_FAILED) break;
    buffers_.push_back({static_cast<unsigned char*>(data), buf.length});
  }
  if (buffers_.size() != request.count) unmap_all();
}

MappedBuffers::~MappedBuffers() { unmap_all(); }

void MappedBuffers::unmap_all() {
  for (const Buffer& b : buffers_) ::munmap(b.data, b.length);
  buffers_.clear();
}

bool start_capture(int fd, const MappedBuffers& buffers) {
  for (unsigned i = 0; i < buffers.size(); ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    if (xioctl(fd, VIDIOC_QBUF, &buf) != 0) return false;
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  return xioctl(fd, VIDIOC_STREAMON, &type) == 0;
}

}  // namespace handgrid::vm
