#include "formats/zones_file.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

using test::format_error_of;
using test::ScratchDir;

constexpr std::string_view kZonesExpected =
    "(expected a top-level zones: list of {name, min: [x, y, z], max: [x, y, z]})";

TEST(FormatsZonesFile, ReadsZonesFromAnyYaml) {
  const ScratchDir dir;
  const auto file =
      dir.write("handgrid.yaml",
                "cameras: {left: /dev/video0}\n"
                "zones:\n"
                "  - {name: cube_vendor, min: [1.0, 0.0, 0.0], max: [1.3, 0.3, 0.15]}\n"
                "  - name: tower\n"
                "    min: [0.7, -0.1, 0]\n"
                "    max: [0.9, 0.3, 0.3]\n");
  const std::vector<Zone> zones = read_zones(file);
  ASSERT_EQ(zones.size(), 2u);
  EXPECT_EQ(zones[0].name, "cube_vendor");
  EXPECT_EQ(zones[0].max_m, cv::Vec3d(1.3, 0.3, 0.15));
  EXPECT_EQ(zones[1].name, "tower");
  EXPECT_EQ(zones[1].min_m, cv::Vec3d(0.7, -0.1, 0));
}

TEST(FormatsZonesFile, RejectsMissingZonesList) {
  const ScratchDir dir;
  const auto file = dir.write("handgrid.yaml", "fps: 60\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ": missing key zones " + std::string(kZonesExpected));
}

TEST(FormatsZonesFile, RejectsZonesThatAreNotAList) {
  const ScratchDir dir;
  const auto file = dir.write("handgrid.yaml", "fps: 60\nzones: tower\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ":2: zones is not a list " + std::string(kZonesExpected));
}

TEST(FormatsZonesFile, RejectsMinAboveMax) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "  - {name: bolt_box, min: [0.3, 0.0, 0.0], max: [0.5, 0.2, 0.1]}\n"
                              "  - {name: tower, min: [0.7, 0.1, 0.3], max: [0.9, 0.3, 0.1]}\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() +
                ":3: zone tower has min z 0.3 above max z 0.1 (expected min <= max on every axis)");
}

TEST(FormatsZonesFile, RejectsZoneWithoutMax) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "  - {name: tower, min: [0.7, 0.1, 0.0]}\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ":2: missing key max (expected [x, y, z] in metres)");
}

TEST(FormatsZonesFile, RejectsZoneWithoutName) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "\n"
                              "  - min: [0.7, 0.1, 0.0]\n"
                              "    max: [0.9, 0.3, 0.3]\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ":3: missing key name (expected a zone name)");
}

TEST(FormatsZonesFile, RejectsCoordinateThatIsNotANumber) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "  - name: tower\n"
                              "    min: [0.7, 0.1, 0.0]\n"
                              "    max: [0.9, 0.3x, 0.3]\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ":4: max y '0.3x' is not a finite number (expected metres)");
}

TEST(FormatsZonesFile, RejectsNanCoordinate) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "  - {name: tower, min: [.nan, 0.1, 0.0], max: [0.9, 0.3, 0.3]}\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ":2: min x '.nan' is not a finite number (expected metres)");
}

TEST(FormatsZonesFile, RejectsCornerWithTwoCoordinates) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "  - {name: tower, min: [0.7, 0.1], max: [0.9, 0.3, 0.3]}\n");
  EXPECT_EQ(
      format_error_of([&] { read_zones(file); }),
      file.string() + ":2: min is not a list of three numbers (expected [x, y, z] in metres)");
}

TEST(FormatsZonesFile, RejectsRepeatedZoneName) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml",
                              "zones:\n"
                              "  - {name: tower, min: [0.7, 0.1, 0], max: [0.9, 0.3, 0.3]}\n"
                              "  - {name: tower, min: [0.7, 0.1, 0], max: [0.9, 0.3, 0.3]}\n");
  EXPECT_EQ(format_error_of([&] { read_zones(file); }),
            file.string() + ":3: zone tower appears twice (expected unique zone names)");
}

TEST(FormatsZonesFile, ReportsYamlSyntaxErrorsWithTheirLine) {
  const ScratchDir dir;
  const auto file = dir.write("dataset.yaml", "zones:\n  - {name: tower, min: [0.7\n");
  const std::string message = format_error_of([&] { read_zones(file); });
  EXPECT_TRUE(message.starts_with(file.string() + ":3: YAML syntax error: ")) << message;
  EXPECT_TRUE(message.ends_with(std::string(kZonesExpected))) << message;
}

}  // namespace
}  // namespace handgrid::formats
