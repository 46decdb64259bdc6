// `handgrid calibrate` as an integrator runs it: help on every step, intrinsics from OpenCV's
// sample photographs, and errors that name the file and the fix.
#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>
#include <opencv2/core/persistence.hpp>

#include <filesystem>

namespace {

const std::filesystem::path kHandgrid = std::filesystem::path(HANDGRID_BIN_DIR) / "handgrid";
const std::filesystem::path kSamples = "/usr/share/doc/opencv-doc/examples/data";

using handgrid::test::ProgramRun;

ProgramRun run(const std::string& arguments) {
  return handgrid::test::run_program(kHandgrid.string() + " " + arguments);
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("calibrate_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CalibrateCommand, EveryStepHasHelp) {
  for (const std::string step : {"", " intrinsics", " extrinsics", " check", " simulate"}) {
    const ProgramRun r = run("calibrate" + step + " --help");
    EXPECT_EQ(r.exit_code, 0) << step << "\n" << r.output;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << step << "\n" << r.output;
  }
}

TEST(CalibrateCommand, IntrinsicsFromOpenCvSamplePhotographs) {
  const auto images = fresh_dir("photos");
  for (const char* name : {"left01.jpg", "left02.jpg", "left03.jpg", "left04.jpg", "left05.jpg",
                           "left06.jpg", "left07.jpg", "left08.jpg", "left09.jpg", "left11.jpg",
                           "left12.jpg", "left13.jpg", "left14.jpg"}) {
    std::filesystem::copy_file(kSamples / name, images / name);
  }
  const auto out = images.parent_path() / "calibrate_photos_intrinsics.yaml";
  const ProgramRun r = run("calibrate intrinsics --camera cam0 --images " + images.string() +
                           " --board 9x6 --square-mm 25 --out " + out.string());
  // Thirteen views: the verdict is either good or asks for more; both write the intrinsics.
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  EXPECT_NE(r.output.find("verdict: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("coverage"), std::string::npos) << r.output;
  cv::FileStorage storage(out.string(), cv::FileStorage::READ);
  ASSERT_TRUE(storage.isOpened()) << r.output;
  cv::Mat K;
  storage["K"] >> K;
  ASSERT_EQ(K.rows, 3);
  // OpenCV's calibration sample: fx = 535.9 px for these views (left_intrinsics.yml).
  EXPECT_NEAR(K.at<double>(0, 0), 535.9, 0.01 * 535.9);
  EXPECT_EQ(static_cast<int>(storage["image_width"]), 640);
}

TEST(CalibrateCommand, IntrinsicsFromSimulatedCharucoViews) {
  const auto dir = fresh_dir("charuco");
  const std::string board =
      " --board charuco:7x5 --square-mm 40 --marker-mm 24 --dictionary DICT_4X4_50";
  const ProgramRun rendered = run("calibrate simulate --out " + dir.string() +
                                  " --views 8 --supersample 1 --seed 4" + board);
  ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
  const auto out = dir / "intrinsics-cam0.yaml";
  const ProgramRun r = run("calibrate intrinsics --camera cam0 --images " +
                           (dir / "cam0").string() + board + " --out " + out.string());
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  cv::FileStorage storage(out.string(), cv::FileStorage::READ);
  ASSERT_TRUE(storage.isOpened()) << r.output;
  cv::Mat K;
  storage["K"] >> K;
  ASSERT_EQ(K.rows, 3);
  // The simulated cameras' focal length (simulator/render/camera_rig.hpp): 520 px. Eight views
  // rendered at one ray per pixel reach it within 2 % (the 0.5 % case is calibration_charuco_test).
  EXPECT_NEAR(K.at<double>(0, 0), 520.0, 0.02 * 520.0) << r.output;
}

TEST(CalibrateCommand, ErrorsNameTheFileAndTheFix) {
  const ProgramRun missing = run("calibrate intrinsics --camera cam0 --images /nonexistent/views");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/views is not a folder"), std::string::npos)
      << missing.output;

  const ProgramRun square_board =
      run("calibrate intrinsics --camera cam0 --images /tmp --board 7x7");
  EXPECT_EQ(square_board.exit_code, 2);
  EXPECT_NE(square_board.output.find("--board 7x7"), std::string::npos) << square_board.output;

  const ProgramRun no_intrinsics = run(
      "calibrate extrinsics --intrinsics0 /nonexistent/i0.yaml --intrinsics1 /nonexistent/i1.yaml"
      " --image0 " +
      (kSamples / "left01.jpg").string() + " --image1 " + (kSamples / "right01.jpg").string() +
      " --origin-m 0,0,0");
  EXPECT_EQ(no_intrinsics.exit_code, 1);
  EXPECT_NE(no_intrinsics.output.find("/nonexistent/i0.yaml"), std::string::npos)
      << no_intrinsics.output;
  EXPECT_NE(no_intrinsics.output.find("calibrate intrinsics"), std::string::npos)
      << no_intrinsics.output;

  const ProgramRun no_marker =
      run("calibrate intrinsics --camera cam0 --images /tmp --board charuco:7x5 --square-mm 40");
  EXPECT_EQ(no_marker.exit_code, 2);
  EXPECT_NE(no_marker.output.find("needs the marker size"), std::string::npos) << no_marker.output;

  const ProgramRun bad_dictionary =
      run("calibrate intrinsics --camera cam0 --images /tmp --board charuco:7x5 --square-mm 40 "
          "--marker-mm 30 --dictionary DICT_9X9_5");
  EXPECT_EQ(bad_dictionary.exit_code, 2);
  EXPECT_NE(bad_dictionary.output.find("DICT_5X5_100"), std::string::npos) << bad_dictionary.output;

  // 10x8 squares carry 40 markers; DICT_APRILTAG_16h5 has 30.
  const ProgramRun small_dictionary =
      run("calibrate intrinsics --camera cam0 --images /tmp --board charuco:10x8 --square-mm 40 "
          "--marker-mm 30 --dictionary DICT_APRILTAG_16h5");
  EXPECT_EQ(small_dictionary.exit_code, 2);
  EXPECT_NE(small_dictionary.output.find("fewer markers than the 40"), std::string::npos)
      << small_dictionary.output;

  const ProgramRun unknown = run("calibrate stereo");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown step stereo"), std::string::npos) << unknown.output;
}

}  // namespace
