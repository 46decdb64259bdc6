// Configuration validation: every problem reported at once with file, line, column and key.
#include "daemon/config/daemon_config.hpp"
#include "tests/daemon/config_problems.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace handgrid::daemon {
namespace {

using test::problems_of;

TEST(DaemonConfig, EmptyFileGivesTheDefaults) {
  const DaemonConfig config = parse_config("", "empty.yaml");
  EXPECT_EQ(config.grid_step_m, 0.05);
  EXPECT_EQ(config.scale_level, 1);
  EXPECT_TRUE(config.replay_loop);
  EXPECT_TRUE(config.replay_recording.empty());
}

TEST(DaemonConfig, ReadsNestedValues) {
  const DaemonConfig config = parse_config(
      "grid:\n  step_m: 0.02\n  origin_m: [0.2, -0.2, 0.0]\ntracker:\n  scale_level: 2\n"
      "cameras:\n  replay:\n    loop: false\n    speed: max\n",
      "a.yaml");
  EXPECT_EQ(config.grid_step_m, 0.02);
  EXPECT_EQ(config.grid_origin_m, cv::Vec3d(0.2, -0.2, 0.0));
  EXPECT_EQ(config.scale_level, 2);
  EXPECT_FALSE(config.replay_loop);
  EXPECT_FALSE(config.replay_recorded_speed);
}

TEST(DaemonConfig, ReportsEveryProblemWithItsPosition) {
  const std::string message = problems_of(
      "grid:\n"
      "  step_m: fast\n"    // line 2: not a number
      "  size_m: [1, 2]\n"  // line 3: wrong length
      "tracker:\n"
      "  scale_level: 7\n"  // line 5: out of range
      "  colour: red\n"     // line 6: unknown key
      "cameras:\n"
      "  replay:\n"
      "    speed: slow\n");  // line 9: not a choice
  EXPECT_NE(message.find("site/handgrid.yaml:2:11: grid.step_m: 'fast' is not a number"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:3:11: grid.size_m: not 3 numbers"), std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:5:16: tracker.scale_level: 7 is out of range "
                         "(expected integer 0 to 3)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:6:11: tracker.colour: unknown key"), std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:9:12: cameras.replay.speed: 'slow' is not allowed "
                         "(expected one of recorded, max)"),
            std::string::npos)
      << message;
}

TEST(DaemonConfig, ReadsZonesAndRejectsBrokenOnes) {
  const DaemonConfig config = parse_config(
      "zones:\n  - {name: tower, min: [0.7, 0.1, 0], max: [1.0, 0.3, 0.3]}\n", "z.yaml");
  ASSERT_EQ(config.zones.size(), 1u);
  EXPECT_EQ(config.zones[0].name, "tower");
  EXPECT_EQ(config.zones[0].max_m, cv::Vec3d(1.0, 0.3, 0.3));
  EXPECT_EQ(config.zones[0].min_m, cv::Vec3d(0.7, 0.1, 0.0));

  std::string message =
      problems_of("zones:\n  - {name: tower, min: [0.7, 0.1, 0], max: [0.5, 0.3, 0.3]}\n");
  EXPECT_NE(message.find("site/handgrid.yaml:2:3: zones: zone 1 'tower': min is above max on "
                         "axis x (expected min <= max)"),
            std::string::npos)
      << message;
  message = problems_of("zones:\n  - {name: tower, min: [0.7, 0.1], max: [1, 1, 1]}\n");
  EXPECT_NE(message.find("zones: zone 1 'tower': min is not 3 numbers"), std::string::npos)
      << message;
}

TEST(DaemonConfig, YamlSyntaxErrorNamesTheLine) {
  const std::string message = problems_of("grid:\n  step_m: [0.05\ntracker: {\n");
  EXPECT_NE(message.find("site/handgrid.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(DaemonConfig, MissingRecordingIsReported) {
  const std::string message =
      problems_of("cameras:\n  replay:\n    recording: no-such-recording\n");
  EXPECT_NE(message.find("cameras.replay.recording: site/no-such-recording holds no "
                         "recording.yaml"),
            std::string::npos)
      << message;
}

TEST(DaemonConfig, UnreadableFileIsReported) {
  try {
    load_config("/nonexistent/handgrid.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/handgrid.yaml: cannot read the file (expected a readable YAML "
                 "file)");
  }
}

TEST(DaemonConfig, ShippedConfigurationIsValidAndDocumentsEveryKey) {
  const std::string path = std::string(HANDGRID_SOURCE_DIR) + "/config/handgrid.yaml";
  EXPECT_NO_THROW(load_config(path));
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Every key of the reference (first cell of each table row) appears, by its last name, in
  // the shipped file.
  std::istringstream reference(config_reference_markdown());
  std::string row;
  int keys = 0;
  while (std::getline(reference, row)) {
    if (row.rfind("| `", 0) != 0) continue;
    const std::string key = row.substr(3, row.find('`', 3) - 3);
    const std::string leaf = key.substr(key.rfind('.') + 1);
    EXPECT_NE(text.find(leaf + ":"), std::string::npos) << key << " missing from " << path;
    ++keys;
  }
  EXPECT_GE(keys, 10);
}

TEST(DaemonConfig, ReferencePageMatchesTheSchema) {
  const std::string path = std::string(HANDGRID_SOURCE_DIR) + "/docs/config.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " is missing: run handgridd --config-reference > docs/config.md";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, config_reference_markdown())
      << "docs/config.md is stale: run handgridd --config-reference > docs/config.md";
}

}  // namespace
}  // namespace handgrid::daemon
