// The serial console's `calibrate` and `selftest` commands on the daemon's cameras, fed with
// rendered frames of the simulated workbench through the frame tap: live intrinsic capture with
// progress and a verdict, extrinsics from the desk board, saving only when unlocked (atomically,
// the previous file kept as .bak), and the aiming check with the movement check.
#include "daemon/console/calibrate_command.hpp"
#include "daemon/console/selftest_command.hpp"
#include "formats/calibration_file.hpp"
#include "simulator/render/calibration_views.hpp"
#include "simulator/render/camera_rig.hpp"
#include "tests/test_time_scale.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

namespace handgrid::daemon {
namespace {

// The feeder's pace and the deadlines are scaled under the emulator: there a pose shown for
// 60 ms passed before the capture had looked at it four times.
using test::scaled;

// Publishes each camera's frames into the tap over and over, as the capture threads would.
class TapFeeder {
 public:
  TapFeeder(std::shared_ptr<FrameTap> tap, std::vector<std::vector<cv::Mat>> frames_per_camera)
      : tap_(std::move(tap)), frames_(std::move(frames_per_camera)) {
    thread_ = std::thread([this] {
      for (std::size_t i = 0; !stop_; ++i) {
        for (std::size_t camera = 0; camera < frames_.size(); ++camera) {
          drivers::CameraFrame frame;
          frame.image = frames_[camera][i % frames_[camera].size()];
          frame.sequence = static_cast<std::int64_t>(i);
          tap_->publish(camera, frame);
        }
        std::this_thread::sleep_for(scaled(std::chrono::milliseconds(5)));
      }
    });
  }
  ~TapFeeder() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::shared_ptr<FrameTap> tap_;
  std::vector<std::vector<cv::Mat>> frames_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("console_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Streams a reply until `until` appears in its output or a (scaled) minute passes.
std::string stream_until(const ConsoleReply& reply, const std::string& until) {
  std::string out = reply.text;
  const auto deadline = std::chrono::steady_clock::now() + scaled(std::chrono::minutes(1));
  while (reply.stream && out.find(until) == std::string::npos &&
         std::chrono::steady_clock::now() < deadline) {
    out += reply.stream();
  }
  return out;
}

TEST(CalibrationConsole, IntrinsicsCaptureShowsProgressAndAVerdict) {
  const RigCalibration rig = sim::make_rig({});
  const sim::CalibrationViewRenderer renderer(
      RigCalibration{rig.image_width, rig.image_height, {rig.cameras[0]}}, sim::WorkbenchLayout{},
      sim::RenderOptions{}, 1);
  sim::AirPoseOptions options;
  options.count = 5;
  options.near_m = 0.35;
  options.far_m = 0.55;
  const sim::ChessboardTarget target;
  std::vector<cv::Mat> frames;
  for (const sim::BoardPose& pose :
       sim::air_board_poses(rig.cameras[0], {rig.image_width, rig.image_height}, target, options)) {
    const cv::Mat view = renderer.render(0, target, pose, static_cast<std::int64_t>(frames.size()));
    for (int i = 0; i < 12; ++i) frames.push_back(view);
  }
  auto tap = std::make_shared<FrameTap>(2);
  CommandInterpreter interpreter("1234");
  CalibrateCommandSetup setup{tap, fresh_dir("intrinsics") / "calibration.yaml", {}, {}};
  setup.capture.target_views = 4;
  setup.capture.require_coverage = false;
  setup.capture.timeout = scaled(setup.capture.timeout);
  add_calibrate_command(interpreter, setup);
  TapFeeder feeder(tap, {frames, frames});

  const std::string out =
      stream_until(interpreter.execute("calibrate intrinsics cam0"), "press a key");
  EXPECT_NE(out.find("views kept 1/4"), std::string::npos) << out;
  EXPECT_NE(out.find("capture ended: enough views"), std::string::npos) << out;
  EXPECT_NE(out.find("verdict: "), std::string::npos) << out;
  const std::string status = interpreter.execute("calibrate").text;
  EXPECT_NE(status.find("calibrate intrinsics cam0   done"), std::string::npos) << status;
  EXPECT_NE(status.find("calibrate intrinsics cam1   to do"), std::string::npos) << status;
}

TEST(CalibrationConsole, ExtrinsicsSaveNeedsUnlockAndKeepsTheOldFile) {
  const RigCalibration truth = sim::make_rig({});
  const sim::WorkbenchLayout layout;
  sim::ChessboardTarget target;
  target.square_m = 0.04;
  const sim::BoardPose desk = sim::desk_board_pose(layout, target);
  const sim::CalibrationViewRenderer renderer(truth, layout, sim::RenderOptions{}, 1);
  const cv::Mat view0 = renderer.render(0, target, desk, 1),
                view1 = renderer.render(1, target, desk, 1);

  const std::filesystem::path file = fresh_dir("extrinsics") / "calibration.yaml";
  // The file in use: the true intrinsics, and cam0 shifted 5 cm as if it had been knocked.
  RigCalibration in_use = truth;
  in_use.cameras[0].t += cv::Vec3d(0.05, 0.0, 0.0);
  formats::write_calibration(file, in_use);

  auto tap = std::make_shared<FrameTap>(2);
  CommandInterpreter interpreter("1234");
  add_calibrate_command(interpreter, {tap, file, {}, scaled(std::chrono::milliseconds(5000))});
  const DaemonConfig config;  // the simulated workbench's volume and zones
  add_selftest_command(interpreter, config, {tap, file, scaled(std::chrono::milliseconds(5000))});
  TapFeeder feeder(tap, {{view0}, {view1}});
  char at[96];
  std::snprintf(at, sizeof at, "%.4f,%.4f,%.4f", desk.first_corner_m[0], desk.first_corner_m[1],
                desk.first_corner_m[2]);

  // Before recalibrating, the self-test sees cam0 has moved.
  const std::string before =
      interpreter.execute(std::string("selftest board=9x6 square-mm=40 at=") + at).text;
  EXPECT_NE(before.find("volume of interest"), std::string::npos) << before;
  EXPECT_NE(before.find("cam0: board reprojects"), std::string::npos) << before;
  EXPECT_NE(before.find("the camera has moved"), std::string::npos) << before;

  EXPECT_NE(interpreter.execute("calibrate board 9x6 40").text.find("squares 40.0 mm"),
            std::string::npos);
  const std::string extrinsics =
      interpreter.execute(std::string("calibrate extrinsics ") + at).text;
  EXPECT_NE(extrinsics.find("verdict: good"), std::string::npos) << extrinsics;

  EXPECT_NE(interpreter.execute("calibrate save").text.find("locked"), std::string::npos);
  EXPECT_EQ(formats::read_calibration(file).cameras[0].t, in_use.cameras[0].t);
  interpreter.execute("unlock 1234");
  const std::string saved = interpreter.execute("calibrate save").text;
  EXPECT_NE(saved.find("saved " + file.string()), std::string::npos) << saved;

  const RigCalibration written = formats::read_calibration(file);
  for (int camera = 0; camera < 2; ++camera) {
    EXPECT_LT(
        cv::norm(camera_centre_m(written.cameras[camera]) - camera_centre_m(truth.cameras[camera])),
        0.005)
        << "cam" << camera;
  }
  EXPECT_EQ(formats::read_calibration(file.string() + ".bak").cameras[0].t, in_use.cameras[0].t);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".part"));

  const std::string after =
      interpreter.execute(std::string("selftest board=9x6 square-mm=40 at=") + at).text;
  EXPECT_EQ(after.find("the camera has moved"), std::string::npos) << after;
}

}  // namespace
}  // namespace handgrid::daemon
