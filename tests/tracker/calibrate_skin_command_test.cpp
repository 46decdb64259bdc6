// handgrid calibrate-skin as an integrator runs it: on a simulated recording it writes a model
// the tracker's file reader accepts; bad inputs fail with the file or option named.
#include "formats/skin_model_file.hpp"

#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

const std::filesystem::path kBin = HANDGRID_BIN_DIR;
// Rendered by the Tracking.SimulateShortRecording fixture (tests/tracking/CMakeLists.txt).
const std::filesystem::path kRecording = HANDGRID_TRACKING_RECORDING;

using handgrid::test::ProgramRun;

ProgramRun calibrate_skin(const std::string& arguments) {
  return handgrid::test::run_program((kBin / "handgrid").string() + " calibrate-skin " + arguments);
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("calibrate_skin_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CalibrateSkinCommand, LearnsFromTruthAndReports) {
  const auto out = fresh_dir("truth") / "skin.yaml";
  const ProgramRun r =
      calibrate_skin(kRecording.string() + " --out " + out.string() + " --stride 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "learning")) << r.output;  // the progress line
  EXPECT_TRUE(contains(r.output, "IoU with the hand areas")) << r.output;
  const handgrid::tracker::SkinModel model = handgrid::formats::read_skin_model(out);
  EXPECT_EQ(model.hue_bins(), handgrid::tracker::SkinModel::kDefaultHueBins);
}

TEST(CalibrateSkinCommand, LearnsFromMarkedRegions) {
  const auto out = fresh_dir("region") / "skin.yaml";
  const ProgramRun r = calibrate_skin(kRecording.string() + " --out " + out.string() +
                                      " --stride 10 --region 200,200,240,200/200,200,240,200");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NO_THROW(handgrid::formats::read_skin_model(out));
}

TEST(CalibrateSkinCommand, TrackerLoadsTheConfiguredModel) {
  const auto dir = fresh_dir("configured");
  const ProgramRun learn = calibrate_skin(kRecording.string() + " --out " +
                                          (dir / "skin.yaml").string() + " --stride 10");
  ASSERT_EQ(learn.exit_code, 0) << learn.output;
  const std::string image = (kRecording / "cam0" / "000000.jpg").string();
  const std::string skin_mask = (kBin / "handgrid").string() + " skin-mask " + image + " --out " +
                                (dir / "mask.png").string() + " --config ";
  std::ofstream(dir / "good.yaml") << "tracker:\n  skin_model: skin.yaml\n";
  EXPECT_EQ(std::system((skin_mask + (dir / "good.yaml").string()).c_str()), 0);
  std::ofstream(dir / "bad.yaml") << "tracker:\n  skin_model: absent.yaml\n";
  const ProgramRun bad = handgrid::test::run_program(skin_mask + (dir / "bad.yaml").string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_TRUE(contains(bad.output, (dir / "absent.yaml").string())) << bad.output;
}

TEST(CalibrateSkinCommand, MissingRecordingIsNamed) {
  const auto dir = fresh_dir("missing");
  const ProgramRun r =
      calibrate_skin((dir / "absent").string() + " --out " + (dir / "skin.yaml").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, (dir / "absent").string())) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "skin.yaml"));
}

TEST(CalibrateSkinCommand, BadRegionIsExplained) {
  const auto dir = fresh_dir("bad_region");
  const std::string out = " --out " + (dir / "skin.yaml").string();
  ProgramRun r = calibrate_skin(kRecording.string() + out + " --region 1,2,3,4");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "2 cameras")) << r.output;
  r = calibrate_skin(kRecording.string() + out + " --region 600,400,100,100/1,2,3,4");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "600,400,100,100")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "skin.yaml"));
}

TEST(CalibrateSkinCommand, UnreadableMaskIsNamed) {
  const auto dir = fresh_dir("bad_mask");
  std::ofstream(dir / "cam0.png") << "not a png";
  const ProgramRun r =
      calibrate_skin(kRecording.string() + " --out " + (dir / "skin.yaml").string() + " --mask " +
                     (dir / "cam0.png").string() + "/" + (dir / "cam1.png").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, (dir / "cam0.png").string())) << r.output;
}

TEST(CalibrateSkinCommand, UnwritableOutputIsNamed) {
  const auto dir = fresh_dir("unwritable");
  const auto out = dir / "no-such-folder" / "skin.yaml";
  const ProgramRun r =
      calibrate_skin(kRecording.string() + " --out " + out.string() + " --stride 20");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "no-such-folder")) << r.output;
}

}  // namespace
