// The daemon's cameras feed the tracker in their native formats: JPEG frames decoded straight
// into I420 and shrunk while decoding to the tracker's scale level, which the tracker takes in
// place of its own halving. On the simulated recording the build renders.
#include "algorithms/tracker/hand_tracker.hpp"
#include "daemon/daemon_setup.hpp"
#include "daemon/pipeline/tracking_pipeline.hpp"
#include "drivers/camera/mjpeg/mjpeg_decoder.hpp"
#include "drivers/camera/replay/replay_camera.hpp"
#include "formats/recording.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <iterator>
#include <thread>

namespace handgrid::daemon {
namespace {

const std::filesystem::path kSimDefault =
    HANDGRID_BUILD_DIR "/share/handgrid/recordings/sim-default";

std::vector<unsigned char> file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Three seconds at 60 fps of the simulated recording: both hands reach, grasp and come back.
constexpr std::size_t kPairs = 180;

tracker::HandTracker default_tracker(const formats::RecordingReader& recording) {
  const tracker::TrackerConfig config = tracker_config_from(DaemonConfig{});
  EXPECT_EQ(config.scale_level, 1);
  return tracker::HandTracker(recording.calibration(), config, tracker::SkinModel::default_model());
}

TEST(NativeFormat, AnImageShrunkBeforehandSkipsTheTrackersHalvingExactly) {
  const auto recording = formats::RecordingReader::open(kSimDefault);
  tracker::HandTracker full = default_tracker(recording);
  tracker::HandTracker halved = default_tracker(recording);
  std::vector<cv::Mat> bgr(2), half(2);
  int valid = 0;
  for (std::size_t f = 0; f < kPairs; ++f) {
    const formats::FrameStamp& stamp = recording.frames()[f];
    for (std::size_t c = 0; c < 2; ++c) {
      bgr[c] = recording.read_image(c, stamp.frame);
      // The area mean of 2x2 pixels, rounded, is the tracker's own halving.
      cv::resize(bgr[c], half[c], cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    }
    const tracker::TrackedHands a = full.update(bgr, stamp.t_us);
    const tracker::TrackedHands b = halved.update(half, stamp.t_us);
    for (const auto& [x, y] : {std::pair{a.left, b.left}, std::pair{a.right, b.right}}) {
      ASSERT_EQ(x.valid, y.valid) << "frame " << stamp.frame;
      if (!x.valid) continue;
      ++valid;
      EXPECT_LT(cv::norm(x.position_m - y.position_m), 1e-9) << "frame " << stamp.frame;
    }
  }
  EXPECT_GT(valid, 200);
}

// Squared distance to the truth summed over the frames where the hand is tracked and present.
struct TruthError {
  double sum_m2 = 0;
  int count = 0;
  void add(const tracker::HandEstimate& hand, const std::optional<cv::Vec3d>& truth_m) {
    if (!hand.valid || !truth_m) return;
    sum_m2 += std::pow(cv::norm(hand.position_m - *truth_m), 2);
    ++count;
  }
  double rms_m() const { return std::sqrt(sum_m2 / std::max(1, count)); }
};

TEST(NativeFormat, I420DecodedAtHalfSizeTracksAsAccuratelyAsFullSizeBgr) {
  const auto recording = formats::RecordingReader::open(kSimDefault);
  ASSERT_EQ(recording.image_path(0, 0).extension(), ".jpg");
  ASSERT_GE(recording.truth().size(), kPairs);
  tracker::HandTracker from_bgr = default_tracker(recording);
  tracker::HandTracker from_i420 = default_tracker(recording);
  drivers::MjpegDecoder decoder;
  std::vector<cv::Mat> bgr(2), i420(2);
  std::vector<double> differences_m;
  TruthError bgr_error, i420_error;
  for (std::size_t f = 0; f < kPairs; ++f) {
    const formats::FrameStamp& stamp = recording.frames()[f];
    for (std::size_t c = 0; c < 2; ++c) {
      bgr[c] = recording.read_image(c, stamp.frame);
      const auto bytes = file_bytes(recording.image_path(c, stamp.frame));
      decoder.decode(bytes.data(), bytes.size(), drivers::PixelFormat::yuv420, 2, i420[c]);
      ASSERT_EQ(i420[c].size(), cv::Size(320, 360));
    }
    const tracker::TrackedHands a = from_bgr.update(bgr, stamp.t_us);
    const tracker::TrackedHands b = from_i420.update(i420, tracker::ImageFormat::i420, stamp.t_us);
    const formats::TruthRow& truth = recording.truth()[f];
    bgr_error.add(a.left, truth.left_m);
    bgr_error.add(a.right, truth.right_m);
    i420_error.add(b.left, truth.left_m);
    i420_error.add(b.right, truth.right_m);
    for (const auto& [x, y] : {std::pair{a.left, b.left}, std::pair{a.right, b.right}}) {
      ASSERT_EQ(x.valid, y.valid) << "frame " << stamp.frame;
      if (x.valid) differences_m.push_back(cv::norm(x.position_m - y.position_m));
    }
  }
  ASSERT_GT(differences_m.size(), 200u);
  std::sort(differences_m.begin(), differences_m.end());
  const double median_m = differences_m[differences_m.size() / 2];
  std::printf(
      "full-size BGR vs I420 decoded at 1/2: error against truth %.1f vs %.1f mm rms; positions "
      "%.1f mm apart (median), %.1f mm at most\n",
      bgr_error.rms_m() * 1e3, i420_error.rms_m() * 1e3, median_m * 1e3,
      differences_m.back() * 1e3);
  // Measured: 18.8 vs 19.3 mm rms, 5.8 mm median, 40 mm at most (docs/cameras.md). Chroma at a
  // quarter of the mask's resolution moves skin edges by a pixel here and there, which moves the
  // sub-cell fit; the accuracy stays.
  EXPECT_LT(std::abs(i420_error.rms_m() - bgr_error.rms_m()), 0.002);
  EXPECT_LT(median_m, 0.010);
}

TEST(NativeFormat, ReplayDecodesJpegIntoI420AtTheRequestedScale) {
  auto recording =
      std::make_shared<const formats::RecordingReader>(formats::RecordingReader::open(kSimDefault));
  drivers::ReplayCamera camera(recording, 1, {false, false, true},
                               std::make_shared<const drivers::ReplayClock>());
  camera.start();
  drivers::MjpegDecoder decoder;
  drivers::CameraFrame frame;
  cv::Mat expected;
  for (const int scale : {2, 4, 8, 1}) {
    camera.request_scale(scale);
    ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(1000)), drivers::CaptureStatus::frame);
    EXPECT_EQ(frame.format, drivers::PixelFormat::yuv420);
    EXPECT_EQ(frame.image.size(), cv::Size(640 / scale, 480 / scale * 3 / 2)) << "1/" << scale;
    const auto bytes = file_bytes(recording->image_path(1, frame.sequence));
    decoder.decode(bytes.data(), bytes.size(), drivers::PixelFormat::yuv420, scale, expected);
    EXPECT_EQ(cv::norm(frame.image, expected, cv::NORM_INF), 0) << "1/" << scale;
  }
}

TEST(NativeFormat, ReplayDeliversPngAsTheBgrItHolds) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "native_png";
  std::filesystem::remove_all(dir);
  formats::RecordingInfo info;
  info.width = 32;
  info.height = 24;
  RigCalibration rig;
  rig.image_width = 32;
  rig.image_height = 24;
  rig.cameras.resize(2);
  {
    formats::RecordingWriter writer(dir, info, rig);
    writer.write_frame(0, {cv::Mat(24, 32, CV_8UC3, cv::Scalar(7, 8, 9)),
                           cv::Mat(24, 32, CV_8UC3, cv::Scalar(1, 2, 3))});
  }
  auto recording =
      std::make_shared<const formats::RecordingReader>(formats::RecordingReader::open(dir));
  drivers::ReplayCamera camera(recording, 0, {false, false, true},
                               std::make_shared<const drivers::ReplayClock>());
  camera.start();
  camera.request_scale(2);  // a PNG cannot shrink while decoding: the full size comes
  drivers::CameraFrame frame;
  ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(1000)), drivers::CaptureStatus::frame);
  EXPECT_EQ(frame.format, drivers::PixelFormat::bgr24);
  EXPECT_EQ(frame.image.size(), cv::Size(32, 24));
  EXPECT_EQ(frame.image.at<cv::Vec3b>(5, 5), cv::Vec3b(7, 8, 9));
}

// Records the scale the pipeline asks for; never delivers a frame.
class ScaleProbeCamera : public drivers::Camera {
 public:
  explicit ScaleProbeCamera(std::atomic<int>& scale) : scale_(scale) {}
  std::string name() const override { return "probe"; }
  void start() override {}
  void stop() override {}
  drivers::CaptureStatus next(drivers::CameraFrame&, std::chrono::milliseconds) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return drivers::CaptureStatus::timeout;
  }
  void request_scale(int scale_denom) override { scale_ = scale_denom; }

 private:
  std::atomic<int>& scale_;
};

int wait_for_scale(const std::atomic<int>& scale, int wanted) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (scale != wanted && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return scale;
}

TEST(NativeFormat, PipelineAsksItsCamerasForTheTrackerScaleAndFullSizeWhileRecording) {
  const RigCalibration rig = formats::RecordingReader::open(kSimDefault).calibration();
  for (const auto& [level, denom] :
       {std::pair{0, 1}, std::pair{1, 2}, std::pair{2, 4}, std::pair{3, 8}, std::pair{4, 8}}) {
    std::atomic<int> scales[2] = {0, 0};
    std::vector<std::unique_ptr<drivers::Camera>> cameras;
    for (auto& scale : scales) cameras.push_back(std::make_unique<ScaleProbeCamera>(scale));
    tracker::TrackerConfig config;
    config.scale_level = level;
    RecordingOptions recording;
    recording.directory = std::filesystem::path(::testing::TempDir()) / "scale_probe";
    auto recorder = std::make_unique<FieldRecorder>(recording, rig, 60);
    TrackingPipeline pipeline(std::move(cameras), rig, config, {}, {}, std::move(recorder));
    pipeline.start();
    EXPECT_EQ(wait_for_scale(scales[0], denom), denom) << "scale level " << level;
    EXPECT_EQ(wait_for_scale(scales[1], denom), denom) << "scale level " << level;
    if (level == 2) {
      EXPECT_EQ(pipeline.recorder()->start().rfind("recording to ", 0), 0u);
      EXPECT_EQ(wait_for_scale(scales[0], 1), 1) << "while recording";
      pipeline.recorder()->stop();
      EXPECT_EQ(wait_for_scale(scales[0], denom), denom) << "after recording";
    }
    pipeline.stop();
  }
}

}  // namespace
}  // namespace handgrid::daemon
