// The programs end to end, as an integrator runs them: simulate a recording, read it back, run
// the daemon on it, stop it with a signal, reject a broken configuration, install.
#include "formats/recording.hpp"
#include "formats/trajectory_dataset.hpp"

#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace {

namespace formats = handgrid::formats;
using handgrid::test::ProgramRun;
using handgrid::test::run_program;

const std::filesystem::path kBin = HANDGRID_BIN_DIR;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("programs_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// Made by the Programs.SimulateShortRecording fixture (tests/cli/CMakeLists.txt) with
// `handgrid simulate --seconds 1.5 --seed 7 --jpeg`.
std::filesystem::path short_recording() { return HANDGRID_PROGRAMS_RECORDING; }

std::filesystem::path write_config(const std::string& name, const std::string& text) {
  const auto dir = fresh_dir(name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "handgrid.yaml") << text;
  return dir / "handgrid.yaml";
}

TEST(Programs, EveryCommandHasHelp) {
  for (const std::string command : {"handgrid --help", "handgrid simulate --help",
                                    "handgrid simulate-trajectories --help", "handgridd --help"}) {
    const ProgramRun r = run_program((kBin / command).string());
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << command;
  }
}

TEST(Programs, UnknownSubcommandAndOptionAreUsageErrors) {
  ProgramRun r = run_program((kBin / "handgrid").string() + " simulat");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown subcommand 'simulat'"), std::string::npos) << r.output;
  r = run_program((kBin / "handgrid").string() + " simulate --out x --second 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown option '--second'"), std::string::npos) << r.output;
}

TEST(Programs, SimulateWritesARecordingTheReaderAccepts) {
  const auto recording = formats::RecordingReader::open(short_recording());
  EXPECT_EQ(recording.info().fps, 60);
  EXPECT_EQ(recording.frames().size(), 90u);  // 1.5 s at 60 fps
  ASSERT_EQ(recording.truth().size(), 90u);
  EXPECT_TRUE(recording.truth()[0].right_m.has_value());
  const cv::Mat image = recording.read_image(1, 89);
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
}

// evaluate-tracking takes any number of recordings, so it must know which options take a value:
// `--skin-model FILE` as two words reaches the skin model reader, which names the file.
TEST(Programs, EvaluateTrackingTakesOptionValuesAsSeparateWords) {
  const ProgramRun r = run_program((kBin / "handgrid").string() + " evaluate-tracking " +
                                   short_recording().string() +
                                   " --skin-model /nonexistent/skin.yaml --float-reference");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("/nonexistent/skin.yaml"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("needs a value"), std::string::npos) << r.output;
}

TEST(Programs, SimulateIsDeterministicForASeed) {
  const auto again = fresh_dir("recording_again");
  // The same program as the fixture's (a cross build's fixture renders natively).
  const ProgramRun r = run_program(std::string(HANDGRID_TEST_SIMULATOR) + " simulate --out " +
                                   again.string() + " --seconds 0.2 --seed 7 --jpeg");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = formats::RecordingReader::open(short_recording());
  const auto b = formats::RecordingReader::open(again);
  for (std::int64_t frame = 0; frame < 12; ++frame) {
    for (std::size_t cam = 0; cam < 2; ++cam) {
      EXPECT_EQ(cv::norm(a.read_image(cam, frame), b.read_image(cam, frame), cv::NORM_INF), 0)
          << "frame " << frame << " cam " << cam;
    }
  }
}

TEST(Programs, SimulateTrajectoriesWritesADataset) {
  const auto dir = fresh_dir("dataset");
  const ProgramRun r = run_program((kBin / "handgrid").string() + " simulate-trajectories --out " +
                                   dir.string() + " --subjects 2 --towers 1 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto dataset = formats::TrajectoryDataset::open(dir);
  EXPECT_EQ(dataset.files().size(), 2u);
  EXPECT_EQ(dataset.subjects().size(), 2u);
  EXPECT_EQ(dataset.info().zones.size(), 3u);
}

TEST(Programs, DaemonTracksBothHandsOfTheReplay) {
  const auto config = write_config(
      "daemon_run", "cameras:\n  replay:\n    recording: " + short_recording().string() +
                        "\n    loop: false\n    speed: max\nlog:\n  hand_positions_hz: 50\n");
  const ProgramRun r = run_program((kBin / "handgridd").string() + " --config " + config.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped after 90 frame pairs"), std::string::npos) << r.output;
  // At least one live line shows both hands with numbers, before or after the left hand's action
  // (on a fast machine every line may come after the decoder's latency).
  const std::regex both_hands(
      R"(left=\( *[0-9.-]+ +[0-9.-]+ +[0-9.-]+\) +(\w+ +)?right=\( *[0-9.-]+)");
  EXPECT_TRUE(std::regex_search(r.output, both_hands)) << r.output;
  // Once the decoder's latency has passed, each line names the recognised action of both hands.
  const std::regex actions(R"(left=\([^)]*\) (idle|reach_bolt|grasp_bolt|retract_bolt|assemble) +)"
                           R"(right=\([^)]*\) (idle|reach_\w+|grasp_\w+|retract_\w+|assemble))");
  EXPECT_TRUE(std::regex_search(r.output, actions)) << r.output;
}

TEST(Programs, DaemonStopsCleanlyOnSigint) {
  const auto config = write_config(
      "daemon_sigint", "cameras:\n  replay:\n    recording: " + short_recording().string() + "\n");
  const ProgramRun r = run_program("timeout --preserve-status -s INT 3 " +
                                   (kBin / "handgridd").string() + " --config " + config.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped on signal"), std::string::npos) << r.output;
}

TEST(Programs, BrokenConfigurationIsRejectedBeforeAnythingStarts) {
  const auto config = write_config("daemon_bad", "grid:\n  step_m: -1\ntracker:\n  skin: 3\n");
  const ProgramRun r =
      run_program((kBin / "handgridd").string() + " --check-config --config " + config.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(config.string() + ":2:11: grid.step_m: -1 is out of range"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(config.string() + ":4:9: tracker.skin: unknown key"), std::string::npos)
      << r.output;
  const ProgramRun good = run_program((kBin / "handgridd").string() + " --check-config --config " +
                                      std::string(HANDGRID_SOURCE_DIR) + "/config/handgrid.yaml");
  EXPECT_EQ(good.exit_code, 0) << good.output;
}

TEST(Programs, InstallGivesTheDocumentedLayout) {
  const auto prefix = fresh_dir("prefix");
  const ProgramRun r = run_program("cmake --install " + std::string(HANDGRID_BUILD_DIR) +
                                   " --prefix " + prefix.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file :
       {"bin/handgrid", "bin/handgridd", "etc/handgrid/handgrid.yaml",
        "share/handgrid/board/raspberry-pi-4.yaml", "share/handgrid/board/x86-dev-host.yaml",
        "share/handgrid/recordings/sim-default/recording.yaml",
        "lib/systemd/system/handgridd.service"}) {
    EXPECT_TRUE(std::filesystem::exists(prefix / file)) << file;
  }
  // The installed daemon finds its installed configuration and recording by itself (a cross
  // build's copy runs under the emulator: HANDGRID_TEST_RUN_PREFIX).
  const ProgramRun check = run_program(std::string(HANDGRID_TEST_RUN_PREFIX) +
                                       (prefix / "bin" / "handgridd").string() + " --check-config");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find((prefix / "etc/handgrid/handgrid.yaml").string()), std::string::npos)
      << check.output;
}

}  // namespace
