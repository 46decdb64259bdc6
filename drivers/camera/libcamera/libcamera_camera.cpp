// One libcamera session per start(): acquire, configure one stream, map its buffers, and cycle
// requests; completed requests are handed from libcamera's thread to next() through a queue.
#include "drivers/camera/libcamera/libcamera_camera.hpp"

#include "drivers/camera/mjpeg/mjpeg_decoder.hpp"

#include <libcamera/libcamera.h>
#include <opencv2/imgproc.hpp>

#include <sys/mman.h>

#include <condition_variable>
#include <deque>
#include <mutex>

namespace handgrid::drivers {
namespace {

// libcamera allows one CameraManager per process; cameras share it while any is alive.
std::shared_ptr<libcamera::CameraManager> shared_manager() {
  static std::mutex mutex;
  static std::weak_ptr<libcamera::CameraManager> weak;
  std::lock_guard lock(mutex);
  auto manager = weak.lock();
  if (!manager) {
    manager = std::shared_ptr<libcamera::CameraManager>(new libcamera::CameraManager,
                                                        [](libcamera::CameraManager* m) {
                                                          m->stop();
                                                          delete m;
                                                        });
    if (manager->start() != 0) throw std::runtime_error("libcamera: the camera manager failed");
    weak = manager;
  }
  return manager;
}

}  // namespace

struct LibcameraCamera::Session {
  std::shared_ptr<libcamera::CameraManager> manager;
  std::shared_ptr<libcamera::Camera> camera;
  std::unique_ptr<libcamera::CameraConfiguration> configuration;
  std::unique_ptr<libcamera::FrameBufferAllocator> allocator;
  std::vector<std::unique_ptr<libcamera::Request>> requests;
  std::map<const libcamera::FrameBuffer*, std::pair<void*, std::size_t>> mappings;
  libcamera::Stream* stream = nullptr;
  MjpegDecoder decoder;
  bool started = false;

  mutable std::mutex mutex;
  std::condition_variable completed_ready;
  std::deque<libcamera::Request*> completed;
  CameraHealth health;

  void on_completed(libcamera::Request* request) {
    if (request->status() == libcamera::Request::RequestCancelled) return;
    {
      std::lock_guard lock(mutex);
      completed.push_back(request);
    }
    completed_ready.notify_one();
  }
  void on_disconnected() {
    {
      std::lock_guard lock(mutex);
      health.state = CameraState::lost;
      health.detail = "libcamera reports the camera disconnected";
    }
    completed_ready.notify_one();
  }

  ~Session() {
    if (started) camera->stop();
    if (camera) {
      camera->requestCompleted.disconnect(this);
      camera->disconnected.disconnect(this);
      camera->release();
    }
    for (const auto& [buffer, mapping] : mappings) ::munmap(mapping.first, mapping.second);
  }
};

LibcameraCamera::LibcameraCamera(LibcameraCameraConfig config) : config_(std::move(config)) {
  stopped_health_.state = CameraState::stopped;
}

LibcameraCamera::~LibcameraCamera() = default;

std::string LibcameraCamera::name() const {
  return "libcamera:" + (config_.id.empty() ? std::to_string(config_.index) : config_.id);
}

void LibcameraCamera::start() {
  if (session_ && session_->health.state == CameraState::streaming) return;
  const std::uint64_t attempts = health().reopen_attempts + (session_ ? 1 : 0);
  session_.reset();
  auto session = std::make_unique<Session>();
  auto fail = [&](const std::string& why) {
    session->health.state = CameraState::lost;
    session->health.detail = name() + ": " + why;
    session->health.reopen_attempts = attempts;
    session_ = std::move(session);
  };
  try {
    session->manager = shared_manager();
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const auto cameras = session->manager->cameras();
  session->camera = config_.id.empty()
                        ? (config_.index < cameras.size() ? cameras[config_.index] : nullptr)
                        : session->manager->get(config_.id);
  if (!session->camera) {
    std::string found;
    for (const auto& camera : cameras) found += (found.empty() ? "" : ", ") + camera->id();
    return fail("libcamera has no such camera; it found " +
                (found.empty() ? std::string("none (is the camera connected, and does libcamera "
                                             "have a pipeline handler for it?)")
                               : found));
  }
  if (session->camera->acquire() != 0) {
    session->camera.reset();
    return fail("busy: another program holds it");
  }
  session->configuration =
      session->camera->generateConfiguration({libcamera::StreamRole::VideoRecording});
  if (!session->configuration || session->configuration->empty()) {
    return fail("offers no video stream");
  }
  libcamera::StreamConfiguration& stream_config = session->configuration->at(0);
  stream_config.pixelFormat = config_.mode.format == CaptureFormat::mjpeg
                                  ? libcamera::formats::MJPEG
                                  : libcamera::formats::YUYV;
  stream_config.size = {static_cast<unsigned>(config_.mode.width),
                        static_cast<unsigned>(config_.mode.height)};
  stream_config.bufferCount = config_.buffers;
  const auto wanted = stream_config;
  if (session->configuration->validate() == libcamera::CameraConfiguration::Invalid ||
      stream_config.pixelFormat != wanted.pixelFormat || stream_config.size != wanted.size) {
    return fail("cannot stream " + capture_mode_text(config_.mode) + " (it offers " +
                stream_config.toString() + ")");
  }
  if (session->camera->configure(session->configuration.get()) != 0) {
    return fail("configure failed");
  }
  session->stream = stream_config.stream();
  session->allocator = std::make_unique<libcamera::FrameBufferAllocator>(session->camera);
  if (session->allocator->allocate(session->stream) < 0) return fail("no buffers");
  for (const auto& buffer : session->allocator->buffers(session->stream)) {
    // Single-plane formats (YUYV, MJPEG): one mapping per buffer.
    const auto& plane = buffer->planes()[0];
    void* data =
        ::mmap(nullptr, plane.offset + plane.length, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
    if (data == MAP_FAILED) return fail("cannot map a buffer");
    session->mappings[buffer.get()] = {data, plane.offset + plane.length};
    auto request = session->camera->createRequest();
    if (!request || request->addBuffer(session->stream, buffer.get()) != 0) {
      return fail("cannot create a request");
    }
    session->requests.push_back(std::move(request));
  }
  session->camera->requestCompleted.connect(session.get(), &Session::on_completed);
  session->camera->disconnected.connect(session.get(), &Session::on_disconnected);
  if (session->camera->start() != 0) return fail("start failed");
  session->started = true;
  for (auto& request : session->requests) session->camera->queueRequest(request.get());
  session->health.state = CameraState::streaming;
  session->health.detail = "streaming " + capture_mode_text(config_.mode) + " through libcamera";
  session->health.reopen_attempts = attempts;
  session_ = std::move(session);
}

void LibcameraCamera::stop() { session_.reset(); }

CameraHealth LibcameraCamera::health() const {
  if (!session_) return stopped_health_;
  std::lock_guard lock(session_->mutex);
  return session_->health;
}

CaptureStatus LibcameraCamera::next(CameraFrame& out, std::chrono::milliseconds timeout) {
  if (!session_) return CaptureStatus::lost;
  Session& s = *session_;
  libcamera::Request* request = nullptr;
  {
    std::unique_lock lock(s.mutex);
    if (s.health.state != CameraState::streaming) return CaptureStatus::lost;
    if (!s.completed_ready.wait_for(lock, timeout, [&] {
          return !s.completed.empty() || s.health.state != CameraState::streaming;
        })) {
      return CaptureStatus::timeout;
    }
    if (s.health.state != CameraState::streaming) return CaptureStatus::lost;
    request = s.completed.front();
    s.completed.pop_front();
  }
  const libcamera::FrameBuffer* buffer = request->buffers().begin()->second;
  const libcamera::FrameMetadata& metadata = buffer->metadata();
  bool delivered = metadata.status == libcamera::FrameMetadata::FrameSuccess;
  if (delivered) {
    const auto& plane = buffer->planes()[0];
    const auto* data =
        static_cast<const unsigned char*>(s.mappings.at(buffer).first) + plane.offset;
    const auto& size = s.configuration->at(0).size;
    if (config_.mode.format == CaptureFormat::mjpeg) {
      try {
        s.decoder.decode(data, metadata.planes()[0].bytesused, PixelFormat::bgr24, 1, out.image);
      } catch (const MjpegError&) {
        delivered = false;
      }
    } else {
      const cv::Mat yuyv(static_cast<int>(size.height), static_cast<int>(size.width), CV_8UC2,
                         const_cast<unsigned char*>(data), s.configuration->at(0).stride);
      cv::cvtColor(yuyv, out.image, cv::COLOR_YUV2BGR_YUYV);
    }
    out.format = PixelFormat::bgr24;
    // libcamera stamps frames in nanoseconds on the clock of the kernel driver (monotonic).
    out.t_us = static_cast<std::int64_t>(metadata.timestamp / 1000);
    out.sequence = metadata.sequence;
  }
  {
    std::lock_guard lock(s.mutex);
    delivered ? ++s.health.frames : ++s.health.dropped;
  }
  request->reuse(libcamera::Request::ReuseBuffers);
  s.camera->queueRequest(request);
  return delivered ? CaptureStatus::frame : CaptureStatus::timeout;
}

}  // namespace handgrid::drivers
