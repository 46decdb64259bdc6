// BGR recording frames to YUYV, and the paced writer.
#include "tests/vm/recording_feeder.hpp"

#include <opencv2/imgproc.hpp>

#include <unistd.h>
#include <chrono>

namespace handgrid::vm {

std::vector<std::vector<unsigned char>> recording_as_yuyv(const formats::RecordingReader& recording,
                                                          std::size_t camera, int width, int height,
                                                          std::size_t max_frames) {
  std::vector<std::vector<unsigned char>> frames;
  for (const auto& stamp : recording.frames()) {
    if (frames.size() == max_frames) break;
    cv::Mat scaled, yuv;
    cv::resize(recording.read_image(camera, stamp.frame), scaled, cv::Size(width, height), 0, 0,
               cv::INTER_AREA);
    // BT.601 with limited range (Y 16-235), what a UVC camera sends and what
    // cv::COLOR_YUV2BGR_YUYV, and so the V4L2 back end, reads back.
    static const cv::Matx34d kBgrToLimitedYuv(24.966 / 255, 128.553 / 255, 65.481 / 255, 16,   //
                                              112.0 / 255, -74.203 / 255, -37.797 / 255, 128,  //
                                              -18.214 / 255, -93.786 / 255, 112.0 / 255, 128);
    cv::transform(scaled, yuv, kBgrToLimitedYuv);
    std::vector<unsigned char> packed(static_cast<std::size_t>(width) * height * 2);
    unsigned char* out = packed.data();
    for (int y = 0; y < height; ++y) {
      const cv::Vec3b* row = yuv.ptr<cv::Vec3b>(y);
      // Each pixel pair shares one U and one V sample: their mean.
      for (int x = 0; x < width; x += 2) {
        *out++ = row[x][0];
        *out++ = static_cast<unsigned char>((row[x][1] + row[x + 1][1] + 1) / 2);
        *out++ = row[x + 1][0];
        *out++ = static_cast<unsigned char>((row[x][2] + row[x + 1][2] + 1) / 2);
      }
    }
    frames.push_back(std::move(packed));
  }
  return frames;
}

RecordingFeeder::RecordingFeeder(int fd, const EncodedFrames& frames, int fps)
    : RecordingFeeder(std::vector<int>{fd}, std::vector<const EncodedFrames*>{&frames}, fps) {}

RecordingFeeder::RecordingFeeder(std::vector<int> fds, std::vector<const EncodedFrames*> frames,
                                 int fps)
    : fds_(std::move(fds)), frames_(std::move(frames)), fps_(fps), thread_([this] { run(); }) {}

RecordingFeeder::~RecordingFeeder() {
  stop_ = true;
  thread_.join();
}

void RecordingFeeder::run() {
  const auto period = std::chrono::microseconds(1'000'000 / fps_);
  auto due = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < frames_[0]->size(); ++k) {
    if (stop_) return;
    for (std::size_t i = 0; i < fds_.size(); ++i) {
      const auto& frame = (*frames_[i])[k];
      if (::write(fds_[i], frame.data(), frame.size()) != static_cast<ssize_t>(frame.size())) {
        failed_ = true;
        return;
      }
    }
    ++written_;
    due += period;
    std::this_thread::sleep_until(due);
  }
}

}  // namespace handgrid::vm
