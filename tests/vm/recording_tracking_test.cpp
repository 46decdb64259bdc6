// The simulated recording's two cameras played into two v4l2loopback cameras at its frame rate,
// captured through the V4L2 back end, paired by capture time and tracked: the hand positions
// match those the tracker finds in the same frames read straight from the recording.
#include <fcntl.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <map>
#include <string_view>
#include <thread>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "algorithms/tracker/hand_tracker.hpp"
#include "drivers/camera/frame_pairer.hpp"
#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "tests/vm/recording_feeder.hpp"
#include "tests/vm/v4l2_device.hpp"

namespace handgrid::vm {
namespace {

using namespace std::chrono_literals;

// The cameras deliver the recording's 640x480 frames at 320x240, the tracker's working size.
constexpr int kWidth = 320;
constexpr int kHeight = 240;
// The first second of the recording: both hands tracked, and little work for a slow guest.
constexpr std::size_t kFrames = 60;

// The calibration of the same cameras for images of half the size: pixel edges scale, so a
// pixel centre c maps to (c + 0.5) / 2 - 0.5 (scale_space.hpp's convention).
RigCalibration half_size(RigCalibration rig) {
  for (auto& camera : rig.cameras) {
    camera.K(0, 0) /= 2;
    camera.K(1, 1) /= 2;
    camera.K(0, 2) = (camera.K(0, 2) + 0.5) / 2 - 0.5;
    camera.K(1, 2) = (camera.K(1, 2) + 0.5) / 2 - 0.5;
  }
  rig.image_width /= 2;
  rig.image_height /= 2;
  return rig;
}

int open_output(const std::string& node) {
  const int fd = ::open(node.c_str(), O_RDWR);
  if (fd < 0) return -1;
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  fmt.fmt.pix.width = kWidth;
  fmt.fmt.pix.height = kHeight;
  fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  fmt.fmt.pix.bytesperline = kWidth * 2;
  fmt.fmt.pix.sizeimage = kWidth * kHeight * 2;
  if (xioctl(fd, VIDIOC_S_FMT, &fmt) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

struct Captured {
  drivers::CameraFrame frame;
  std::size_t recording_index = 0;
};

TEST(RecordingTracking, PositionsFromLoopbackCamerasMatchTheRecordingReadDirectly) {
  const auto recording = formats::RecordingReader::open(HANDGRID_VM_RECORDING);
  const EncodedFrames yuyv[2] = {recording_as_yuyv(recording, 0, kWidth, kHeight, kFrames),
                                 recording_as_yuyv(recording, 1, kWidth, kHeight, kFrames)};
  std::map<std::string_view, std::size_t> index_of[2];
  for (int c = 0; c < 2; ++c) {
    for (std::size_t i = 0; i < yuyv[c].size(); ++i) {
      index_of[c].emplace(
          std::string_view(reinterpret_cast<const char*>(yuyv[c][i].data()), yuyv[c][i].size()), i);
    }
  }
  const std::string nodes[2] = {video_node_of_card("handgrid-pair-cam0"),
                                video_node_of_card("handgrid-pair-cam1")};
  ASSERT_FALSE(nodes[0].empty() || nodes[1].empty()) << "loopback cameras of devices.sh missing";
  UniqueFd outputs[2] = {UniqueFd(open_output(nodes[0])), UniqueFd(open_output(nodes[1]))};
  ASSERT_TRUE(outputs[0].valid() && outputs[1].valid()) << std::strerror(errno);

  // One frame first, so the loopback nodes turn into cameras and capture can start streaming
  // before the recording plays.
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(::write(outputs[c].get(), yuyv[c][0].data(), yuyv[c][0].size()),
              static_cast<ssize_t>(yuyv[c][0].size()))
        << std::strerror(errno);
  }

  // Raw YUYV out of the cameras, so each frame can be told by its bytes; a stall ends capture
  // once the feeder has played the whole recording.
  std::vector<Captured> captured[2];
  std::atomic<int> streaming{0};
  auto capture = [&](int c) {
    drivers::V4l2CameraConfig config;
    config.device = nodes[c];
    config.mode = {drivers::CaptureFormat::yuyv, kWidth, kHeight,
                   static_cast<double>(recording.info().fps)};
    config.output = drivers::PixelFormat::yuyv;
    config.lock_controls = false;
    config.stall_timeout = 2000ms;
    drivers::V4l2Camera camera(config);
    camera.start();
    ++streaming;
    drivers::CameraFrame frame;
    while (camera.next(frame, 10000ms) == drivers::CaptureStatus::frame) {
      const auto found = index_of[c].find(std::string_view(
          reinterpret_cast<const char*>(frame.image.data), frame.image.total() * 2));
      if (found == index_of[c].end()) continue;  // a frame torn by a late reader
      // The priming frame comes again as the recording's first.
      if (!captured[c].empty() && found->second <= captured[c].back().recording_index) continue;
      captured[c].push_back({frame, found->second});
      frame = {};
    }
  };
  std::thread t0(capture, 0), t1(capture, 1);
  while (streaming < 2) std::this_thread::sleep_for(2ms);
  {
    RecordingFeeder feeder({outputs[0].get(), outputs[1].get()}, {&yuyv[0], &yuyv[1]},
                           recording.info().fps);
    t0.join();
    t1.join();
    EXPECT_FALSE(feeder.failed()) << std::strerror(errno);
  }
  ASSERT_GE(captured[0].size(), 5u);
  ASSERT_GE(captured[1].size(), 5u);

  // Pairing as the daemon does it, then the tracker on the pairs.
  const std::int64_t period_us = 1'000'000 / recording.info().fps;
  drivers::FramePairer pairer(period_us / 2, 4);
  std::size_t next[2] = {0, 0};
  std::vector<std::pair<drivers::FramePair, std::size_t>> pairs;
  std::size_t mismatched = 0;
  while (next[0] < captured[0].size() || next[1] < captured[1].size()) {
    const bool take0 = next[1] >= captured[1].size() ||
                       (next[0] < captured[0].size() &&
                        captured[0][next[0]].frame.t_us <= captured[1][next[1]].frame.t_us);
    const int c = take0 ? 0 : 1;
    drivers::CameraFrame frame = captured[c][next[c]].frame;
    // The recording index rides along in the sequence number, to check the pairing.
    frame.sequence = static_cast<std::int64_t>(captured[c][next[c]].recording_index);
    ++next[c];
    pairer.push(c, std::move(frame));
    while (auto pair = pairer.pop()) {
      if (pair->frames[0].sequence != pair->frames[1].sequence) {
        ++mismatched;
        continue;
      }
      const auto index = static_cast<std::size_t>(pair->frames[0].sequence);
      pairs.emplace_back(std::move(*pair), index);
    }
  }
  // v4l2loopback hands the reader the writer's own buffers: a reader the loaded guest delays
  // past the buffer ring gets a later frame's bytes under an earlier frame's stamp, and such a
  // frame can pair with its partner's neighbour. Real cameras fill each buffer once.
  EXPECT_LE(mismatched, pairs.size() / 10) << "frames of one moment must pair with each other";
  ASSERT_GE(pairs.size(), 5u) << captured[0].size() << " and " << captured[1].size()
                              << " frames captured";

  tracker::TrackerConfig live_config;
  live_config.scale_level = 0;  // the cameras already deliver the working size
  tracker::HandTracker live(half_size(recording.calibration()), live_config,
                            tracker::SkinModel::default_model());
  tracker::HandTracker direct(recording.calibration(), tracker::TrackerConfig{},
                              tracker::SkinModel::default_model());
  const auto& stamps = recording.frames();
  std::vector<double> differences_m;
  for (const auto& [pair, index] : pairs) {
    std::vector<cv::Mat> live_images(2), direct_images(2);
    for (int c = 0; c < 2; ++c) {
      cv::cvtColor(pair.frames[c].image, live_images[c], cv::COLOR_YUV2BGR_YUYV);
      direct_images[c] = recording.read_image(c, stamps[index].frame);
    }
    // Both trackers see the same frames at the same recorded times.
    const auto live_hands = live.update(live_images, stamps[index].t_us);
    const auto direct_hands = direct.update(direct_images, stamps[index].t_us);
    for (const auto& [a, b] : {std::pair{&live_hands.left, &direct_hands.left},
                               std::pair{&live_hands.right, &direct_hands.right}}) {
      if (!a->valid || !b->valid) continue;
      differences_m.push_back(cv::norm(a->position_m - b->position_m));
    }
  }
  const int compared = static_cast<int>(differences_m.size());
  ASSERT_GE(compared, static_cast<int>(pairs.size()) / 2) << "hands should be tracked";
  // YUYV's shared chroma and its 8-bit round trip move skin pixels at the mask's edge only, so
  // most positions agree to millimetres; now and then the candidate stage picks a neighbouring
  // peak for one frame (docs/accuracy.md), a jump of up to a grid cell (5 cm). Measured over
  // 116 positions of 60 pairs: median 3.1 mm, 90th percentile 14.4 mm, largest 23.8 mm.
  std::sort(differences_m.begin(), differences_m.end());
  const double median_m = differences_m[differences_m.size() / 2];
  const double p90_m = differences_m[differences_m.size() * 9 / 10];
  std::cout << "compared " << compared << " hand positions of " << pairs.size()
            << " pairs: median difference " << median_m * 1000 << " mm, 90th percentile "
            << p90_m * 1000 << " mm, largest " << differences_m.back() * 1000 << " mm\n";
  EXPECT_LT(median_m, 0.005);
  EXPECT_LT(p90_m, 0.02);
  EXPECT_LT(differences_m.back(), 0.08);
}

}  // namespace
}  // namespace handgrid::vm
