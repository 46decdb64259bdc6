// Finding and driving V4L2 device nodes in the VM tests, by driver name rather than by number:
// the order vivid and v4l2loopback nodes appear in is the kernel's business.
#pragma once

#include <linux/videodev2.h>

#include <cstddef>
#include <string>
#include <vector>

#include "tests/vm/unique_fd.hpp"

namespace handgrid::vm {

// ioctl that retries when a signal interrupts it, as V4L2 asks of every caller.
int xioctl(int fd, unsigned long request, void* arg);

// The /dev/videoN nodes whose VIDIOC_QUERYCAP driver field is `driver`, in node order.
std::vector<std::string> video_nodes_of_driver(const std::string& driver);

// The /dev/videoN node whose VIDIOC_QUERYCAP card field is `card`, or empty.
std::string video_node_of_card(const std::string& card);

// Streaming buffers mapped into the process, unmapped on destruction.
class MappedBuffers {
 public:
  // Requests `count` MMAP buffers of `type` on fd and maps each; empty() on failure.
  MappedBuffers(int fd, v4l2_buf_type type, unsigned count);
  ~MappedBuffers();
  MappedBuffers(const MappedBuffers&) = delete;
  MappedBuffers& operator=(const MappedBuffers&) = delete;

  bool empty() const { return buffers_.empty(); }
  std::size_t size() const { return buffers_.size(); }
  const unsigned char* data(std::size_t index) const { return buffers_[index].data; }
  std::size_t length(std::size_t index) const { return buffers_[index].length; }

 private:
  struct Buffer {
    unsigned char* data;
    std::size_t length;
  };
  void unmap_all();

  std::vector<Buffer> buffers_;
};

// Queues every mapped capture buffer and starts streaming; false (errno set) on failure.
bool start_capture(int fd, const MappedBuffers& buffers);

}  // namespace handgrid::vm
