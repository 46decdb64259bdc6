// handgrid evaluate-recording as an integrator runs it: scores worked out by hand on a recording
// whose truth and decoded actions the test writes, a decoded file that misses a frame named in
// the error, and the command's own tracking and decoding agreeing with track, decode and a
// scored actions.csv on a short rendered recording.
#include "formats/actions_file.hpp"
#include "formats/recording.hpp"
#include "formats/truth_file.hpp"

#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
namespace formats = handgrid::formats;
using handgrid::Action;
using handgrid::test::ProgramRun;
using handgrid::test::run_program;

const fs::path kBin = HANDGRID_BIN_DIR;
const std::string kZones = std::string(HANDGRID_SOURCE_DIR) + "/config/handgrid.yaml";

std::string tool() { return (kBin / "handgrid").string(); }

// Made by the Programs.SimulateShortRecording fixture: 90 frame pairs (1.5 s at 60 fps).
fs::path short_recording() { return HANDGRID_PROGRAMS_RECORDING; }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("evaluate_recording_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The report's totals, from the "hands" key on: what two routes to the same labels must share.
std::string hands_section(const fs::path& report) {
  const std::string text = read_text(report);
  const auto at = text.find("\"hands\"");
  EXPECT_NE(at, std::string::npos) << text;
  return at == std::string::npos ? std::string() : text.substr(at);
}

// A copy of the short recording whose truth labels are replaced: left idle for frames 0-29,
// reach_bolt 30-59, assemble 60-89; right idle throughout.
fs::path recording_with_known_truth(const std::string& name) {
  const fs::path dir = fresh_dir(name) / "recording";
  fs::copy(short_recording(), dir, fs::copy_options::recursive);
  std::vector<formats::TruthRow> truth = formats::RecordingReader::open(dir).truth();
  EXPECT_EQ(truth.size(), 90u);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    truth[i].left_action = i < 30 ? Action::idle : i < 60 ? Action::reach_bolt : Action::assemble;
    truth[i].right_action = Action::idle;
  }
  formats::write_truth(dir / "truth.csv", truth);
  return dir;
}

// Left: 0-29 idle, 30-44 grasp_bolt, 45-59 reach_bolt, 60-79 assemble, 80-89 idle.
// Right: 0-8 assemble, the rest idle.
std::vector<formats::ActionRow> known_decoding(const fs::path& recording) {
  std::vector<formats::ActionRow> rows;
  const formats::RecordingReader reader = formats::RecordingReader::open(recording);
  for (const auto& t : reader.truth()) {
    const std::int64_t i = t.frame;
    formats::ActionRow row{t.frame, t.t_us, Action::idle, Action::idle};
    if (i >= 30 && i < 45) row.left_action = Action::grasp_bolt;
    if (i >= 45 && i < 60) row.left_action = Action::reach_bolt;
    if (i >= 60 && i < 80) row.left_action = Action::assemble;
    if (i < 9) row.right_action = Action::assemble;
    rows.push_back(row);
  }
  return rows;
}

TEST(CliEvaluateRecording, HasHelp) {
  const ProgramRun r = run_program(tool() + " evaluate-recording --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Usage:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--actions"), std::string::npos) << r.output;
}

TEST(CliEvaluateRecording, ScoresAnActionsFileAsWorkedOutByHand) {
  const fs::path recording = recording_with_known_truth("by_hand");
  const fs::path actions = recording.parent_path() / "actions.csv";
  const fs::path report = recording.parent_path() / "report.json";
  formats::write_actions(actions, known_decoding(recording));
  const ProgramRun r = run_program(tool() + " evaluate-recording " + recording.string() +
                                   " --actions " + actions.string() + " --out " + report.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Left: strict 30 + 15 + 20 = 65 of 90; grasp_bolt for reach_bolt is the same general movement
  // (taking a bolt), so 30 + 30 + 20 = 80 of 90. Right: 81 of 90 both ways.
  EXPECT_NE(r.output.find("left  general-movement accuracy 0.8889, strict 0.7222, 90 frames"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("right general-movement accuracy 0.9000, strict 0.9000, 90 frames"),
            std::string::npos)
      << r.output;
  const std::string json = read_text(report);
  // Rows truth, columns decoded, in the order idle, reach_cube, grasp_cube, retract_cube,
  // reach_bolt, grasp_bolt, retract_bolt, assemble.
  EXPECT_NE(json.find("\"confusion\": [[30, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0], "
                      "[0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0], "
                      "[0, 0, 0, 0, 15, 15, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0], "
                      "[0, 0, 0, 0, 0, 0, 0, 0], [10, 0, 0, 0, 0, 0, 0, 20]]"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"confusion\": [[81, 0, 0, 0, 0, 0, 0, 9], "), std::string::npos) << json;
}

TEST(CliEvaluateRecording, ActionsMissingAFrameAreRefusedNamingFileAndFrame) {
  const fs::path recording = recording_with_known_truth("missing_frame");
  const fs::path actions = recording.parent_path() / "actions.csv";
  std::vector<formats::ActionRow> rows = known_decoding(recording);
  rows.erase(rows.begin() + 41);
  formats::write_actions(actions, rows);
  const ProgramRun r = run_program(tool() + " evaluate-recording " + recording.string() +
                                   " --actions " + actions.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(actions.string() + " has no row for frame 41"), std::string::npos)
      << r.output;
}

TEST(CliEvaluateRecording, DecodingNeedsZones) {
  const ProgramRun r =
      run_program(tool() + " evaluate-recording " + short_recording().string() + " --online");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--zones"), std::string::npos) << r.output;
}

// The command's own route (track, decode, score) gives the same scores as the tools an
// integrator would chain by hand, offline and online.
TEST(CliEvaluateRecording, OwnTrackingAgreesWithTrackThenDecode) {
  const fs::path dir = fresh_dir("agree");
  const std::string rec = short_recording().string();
  const fs::path track = dir / "track.csv";
  ProgramRun r = run_program(tool() + " track " + rec + " --out " + track.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string decoder : {"", " --online"}) {
    const fs::path actions = dir / "actions.csv";
    const fs::path own = dir / "own.json";
    const fs::path chained = dir / "chained.json";
    r = run_program(tool() + " decode --zones " + kZones + " --input " + track.string() +
                    " --out " + actions.string() + decoder);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_program(tool() + " evaluate-recording " + rec + " --zones " + kZones + " --out " +
                    own.string() + decoder);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("handgrid evaluate-recording: 1/1 done"), std::string::npos)
        << r.output;
    r = run_program(tool() + " evaluate-recording " + rec + " --actions " + actions.string() +
                    " --out " + chained.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string own_totals = hands_section(own);
    EXPECT_NE(own_totals.find("\"frames\": 90"), std::string::npos) << own_totals;
    EXPECT_EQ(own_totals, hands_section(chained)) << "decoder:" << decoder;
  }
}

}  // namespace
