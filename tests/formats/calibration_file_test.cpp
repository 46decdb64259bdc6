#include "formats/calibration_file.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace handgrid::formats {
namespace {

using test::format_error_of;
using test::kCalibrationFixture;
using test::ScratchDir;

constexpr std::string_view kExpectedFile =
    "an OpenCV YAML calibration (%YAML:1.0) with image_width, image_height and camN_K, camN_D, "
    "camN_R, camN_t";

std::string replaced(std::string_view text, std::string_view from, std::string_view to) {
  std::string result(text);
  const std::size_t at = result.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) result.replace(at, from.size(), to);
  return result;
}

// Everything from `key` to the next key (or the end), cut out.
std::string without_key(std::string_view text, std::string_view key) {
  std::string result(text);
  const std::size_t start = result.find(std::string(key) + ":");
  EXPECT_NE(start, std::string::npos) << key;
  if (start == std::string::npos) return result;
  std::size_t end = result.find("\ncam", start);
  end = end == std::string::npos ? result.size() : end + 1;
  result.erase(start, end - start);
  return result;
}

TEST(FormatsCalibrationFile, ReadsHandWrittenFixture) {
  const ScratchDir dir;
  const RigCalibration rig = read_calibration(dir.write("calibration.yaml", kCalibrationFixture));
  EXPECT_EQ(rig.image_width, 640);
  EXPECT_EQ(rig.image_height, 480);
  ASSERT_EQ(rig.cameras.size(), 2u);
  const CameraCalibration& cam0 = rig.cameras[0];
  EXPECT_EQ(cam0.K(0, 0), 610.5);
  EXPECT_EQ(cam0.K(0, 2), 319.5);
  EXPECT_EQ(cam0.K(1, 1), 611.25);
  EXPECT_EQ(cam0.K(1, 2), 239.75);
  EXPECT_EQ(cam0.K(2, 2), 1.0);
  EXPECT_EQ(cam0.D, (cv::Vec<double, 5>(-0.12, 0.034, 0.001, -0.002, 0.0005)));
  EXPECT_EQ(cam0.R(1, 2), -1.0);
  EXPECT_EQ(cam0.R(2, 1), 1.0);
  EXPECT_EQ(cam0.t, cv::Vec3d(-0.85, 0.45, 0.9));
  EXPECT_EQ(rig.cameras[1].R(2, 0), -1.0);
  EXPECT_EQ(rig.cameras[1].t, cv::Vec3d(0.1, 0.45, 1.25));
}

TEST(FormatsCalibrationFile, AcceptsCrlfLineEnds) {
  const ScratchDir dir;
  std::string crlf;
  for (char c : kCalibrationFixture) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const RigCalibration rig = read_calibration(dir.write("calibration.yaml", crlf));
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[1].t, cv::Vec3d(0.1, 0.45, 1.25));
}

TEST(FormatsCalibrationFile, RoundTrips) {
  const ScratchDir dir;
  RigCalibration rig;
  rig.image_width = 1280;
  rig.image_height = 720;
  CameraCalibration camera;
  camera.K = cv::Matx33d(912.345678901, 0, 640.1, 0, 913.5, 360.2, 0, 0, 1);
  camera.D = cv::Vec<double, 5>(-0.1, 0.01, 1e-4, -2e-4, 0.003);
  camera.R = cv::Matx33d(0.36, 0.48, -0.8, -0.8, 0.6, 0, 0.48, 0.64, 0.6);
  camera.t = cv::Vec3d(0.1 + 0.2, -0.45, 1.3);
  rig.cameras = {camera, CameraCalibration{}};
  write_calibration(dir / "calibration.yaml", rig);

  const RigCalibration read = read_calibration(dir / "calibration.yaml");
  EXPECT_EQ(read.image_width, 1280);
  EXPECT_EQ(read.image_height, 720);
  ASSERT_EQ(read.cameras.size(), 2u);
  EXPECT_EQ(read.cameras[0].K, camera.K);
  EXPECT_EQ(read.cameras[0].D, camera.D);
  EXPECT_EQ(read.cameras[0].R, camera.R);
  EXPECT_EQ(read.cameras[0].t, camera.t);
  EXPECT_EQ(read.cameras[1].K, cv::Matx33d::eye());
}

TEST(FormatsCalibrationFile, WritesOpenCvYamlWithTheDocumentedShapes) {
  const ScratchDir dir;
  RigCalibration rig;
  rig.cameras = {CameraCalibration{}};
  write_calibration(dir / "calibration.yaml", rig);
  const std::string text = test::file_text(dir / "calibration.yaml");
  EXPECT_TRUE(text.starts_with("%YAML:1.0\n")) << text;
  EXPECT_NE(text.find("cam0_K: !!opencv-matrix\n   rows: 3\n   cols: 3\n"), std::string::npos);
  EXPECT_NE(text.find("cam0_D: !!opencv-matrix\n   rows: 1\n   cols: 5\n"), std::string::npos);
  EXPECT_NE(text.find("cam0_t: !!opencv-matrix\n   rows: 3\n   cols: 1\n"), std::string::npos);
}

TEST(FormatsCalibrationFile, RejectsMissingFile) {
  const ScratchDir dir;
  EXPECT_EQ(format_error_of([&] { read_calibration(dir / "calibration.yaml"); }),
            (dir / "calibration.yaml").string() + ": does not exist (expected " +
                std::string(kExpectedFile) + ")");
}

TEST(FormatsCalibrationFile, RejectsMatrixOfWrongSize) {
  const ScratchDir dir;
  const auto file = dir.write(
      "calibration.yaml",
      replaced(
          kCalibrationFixture,
          "   cols: 3\n   dt: d\n   data: [ 610.5, 0., 319.5, 0., 611.25, 239.75, 0., 0., 1. ]",
          "   cols: 2\n   dt: d\n   data: [ 610.5, 0., 0., 611.25, 0., 0. ]"));
  EXPECT_EQ(
      format_error_of([&] { read_calibration(file); }),
      file.string() + ":5: cam0_K is 3x2 (expected a 3x3 !!opencv-matrix, the intrinsic matrix)");
}

TEST(FormatsCalibrationFile, RejectsDistortionOfWrongSize) {
  const ScratchDir dir;
  const auto file = dir.write(
      "calibration.yaml",
      replaced(kCalibrationFixture, "   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]",
               "   cols: 4\n   dt: d\n   data: [ 0., 0., 0., 0. ]"));
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() +
                ":30: cam1_D is 1x4 (expected a 1x5 !!opencv-matrix, distortion k1 k2 p1 p2 k3)");
}

TEST(FormatsCalibrationFile, RejectsMissingCameraKey) {
  const ScratchDir dir;
  const auto file = dir.write("calibration.yaml", without_key(kCalibrationFixture, "cam1_t"));
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() +
                ": missing key cam1_t (expected a 3x1 !!opencv-matrix, the translation world -> "
                "camera in metres)");
}

TEST(FormatsCalibrationFile, RejectsMissingImageSize) {
  const ScratchDir dir;
  const auto file =
      dir.write("calibration.yaml", replaced(kCalibrationFixture, "image_height: 480\n", ""));
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() + ": missing key image_height (expected the image size in pixels)");
}

TEST(FormatsCalibrationFile, RejectsFractionalImageSize) {
  const ScratchDir dir;
  const auto file = dir.write(
      "calibration.yaml", replaced(kCalibrationFixture, "image_width: 640", "image_width: 640.5"));
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() +
                ":3: image_width is not a positive integer (expected the image size in pixels)");
}

TEST(FormatsCalibrationFile, RejectsFileWithoutCameras) {
  const ScratchDir dir;
  const auto file =
      dir.write("calibration.yaml", "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n");
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() +
                ": missing key cam0_K (expected a 3x3 !!opencv-matrix, the intrinsic matrix)");
}

TEST(FormatsCalibrationFile, RejectsMatrixThatIsNotAMatrix) {
  const ScratchDir dir;
  const auto file = dir.write("calibration.yaml",
                              "%YAML:1.0\n---\nimage_width: 640\n"
                              "image_height: 480\ncam0_K: 600\n");
  EXPECT_EQ(
      format_error_of([&] { read_calibration(file); }),
      file.string() +
          ":5: cam0_K is not a matrix (expected a 3x3 !!opencv-matrix, the intrinsic matrix)");
}

TEST(FormatsCalibrationFile, TurnsParserErrorsIntoFormatErrors) {
  const ScratchDir dir;
  const auto file = dir.write(
      "calibration.yaml", "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n  cam0_K: [1,\n");
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() + ":5: cannot be parsed: Incorrect indentation (expected " +
                std::string(kExpectedFile) + ")");
}

TEST(FormatsCalibrationFile, RejectsFileWithoutYamlHeader) {
  const ScratchDir dir;
  const auto file = dir.write("calibration.yaml", "image_width: 640\nimage_height: 480\n");
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() + ":1: does not start with %YAML:1.0 (expected " +
                std::string(kExpectedFile) + ")");
}

TEST(FormatsCalibrationFile, RejectsEmptyFile) {
  const ScratchDir dir;
  const auto file = dir.write("calibration.yaml", "");
  EXPECT_EQ(format_error_of([&] { read_calibration(file); }),
            file.string() + ": is empty (expected " + std::string(kExpectedFile) + ")");
}

TEST(FormatsCalibrationFile, FindsTheLineOfAKey) {
  const ScratchDir dir;
  const auto file = dir.write("calibration.yaml", kCalibrationFixture);
  EXPECT_EQ(calibration_key_line(file, "image_height"), 4);
  EXPECT_EQ(calibration_key_line(file, "cam1_K"), 25);
  EXPECT_EQ(calibration_key_line(file, "cam2_K"), 0);
}

}  // namespace
}  // namespace handgrid::formats
