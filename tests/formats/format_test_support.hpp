// Scratch directories and error capture shared by the formats tests.
#pragma once

#include "formats/format_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace handgrid::formats::test {

// A two-camera 640x480 calibration.yaml as cv::FileStorage writes it, with hand-picked numbers.
// Keys start on lines 3 (image_width), 4, 5 (cam0_K), 10, 15, 20, 25 (cam1_K), 30, 35, 40.
inline constexpr std::string_view kCalibrationFixture = R"(%YAML:1.0
---
image_width: 640
image_height: 480
cam0_K: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 610.5, 0., 319.5, 0., 611.25, 239.75, 0., 0., 1. ]
cam0_D: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.12, 0.034, 0.001, -0.002, 0.0005 ]
cam0_R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 0., -1., 0., 1., 0. ]
cam0_t: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.85, 0.45, 0.9 ]
cam1_K: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 600., 0., 320., 0., 600., 240., 0., 0., 1. ]
cam1_D: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
cam1_R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 0., 1., 0., 0., 0., -1., -1., 0., 0. ]
cam1_t: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 0.1, 0.45, 1.25 ]
)";

// A fresh directory under ::testing::TempDir(), unique to this process and test, removed again
// when the object goes.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(std::string_view name) const { return path_ / name; }
  // Writes `text` byte for byte (no line-end translation); creates parent directories.
  std::filesystem::path write(std::string_view name, std::string_view text) const;

 private:
  std::filesystem::path path_;
};

// The whole content of a file, byte for byte.
std::string file_text(const std::filesystem::path& file);

// The what() of the FormatError that `read` throws; an empty string and a test failure when it
// throws none.
template <typename Read>
std::string format_error_of(Read&& read) {
  try {
    read();
  } catch (const FormatError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected a FormatError";
  return {};
}

}  // namespace handgrid::formats::test
