// Skin model files: what is written reads back bin for bin, the old file survives a failed
// write, and broken files are rejected with the file and line named.
#include "formats/skin_model_file.hpp"
#include "formats/format_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace handgrid::formats {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("skin_model_file_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SkinModelFile, RoundTrip) {
  const std::vector<float> probability = {0.f, 0.25f, 1.f, 0.5f, 0.125f, 0.75f};
  const tracker::SkinModel model(2, 3, probability);
  const auto file = fresh_dir("round_trip") / "skin.yaml";
  write_skin_model(file, model, "a test");
  const tracker::SkinModel back = read_skin_model(file);
  ASSERT_EQ(back.hue_bins(), 2);
  ASSERT_EQ(back.saturation_bins(), 3);
  for (int h = 0; h < 2; ++h) {
    for (int s = 0; s < 3; ++s) EXPECT_EQ(back.bin_probability(h, s), probability[h * 3 + s]);
  }
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
}

TEST(SkinModelFile, FailedWriteKeepsTheOldModel) {
  const auto dir = fresh_dir("failed_write");
  const auto file = dir / "skin.yaml";
  write_skin_model(file, tracker::SkinModel(1, 1, {0.5f}), "old");
  // A directory where the temporary file would go makes the write fail before the rename.
  std::filesystem::create_directories(dir / "skin.yaml.partial");
  EXPECT_THROW(write_skin_model(file, tracker::SkinModel(1, 1, {1.f}), "new"), FormatError);
  EXPECT_EQ(read_skin_model(file).bin_probability(0, 0), 0.5f);
}

void expect_rejected(const std::string& name, const std::string& text, int line,
                     const std::string& words) {
  const auto file = fresh_dir(name) / "skin.yaml";
  std::ofstream(file) << text;
  try {
    read_skin_model(file);
    ADD_FAILURE() << name << " was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), file) << name;
    EXPECT_EQ(e.line(), line) << name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(SkinModelFile, BrokenFilesNameFileAndLine) {
  expect_rejected("missing", "", 0, "");
  expect_rejected("format",
                  "format: handgrid-model/1\nhue_bins: 1\nsaturation_bins: 1\n"
                  "probability: [[0.5]]\n",
                  1, "not supported");
  expect_rejected("rows",
                  "format: handgrid-skin-model/1\nhue_bins: 2\nsaturation_bins: 1\n"
                  "probability: [[0.5]]\n",
                  4, "hue_bins rows");
  expect_rejected("range",
                  "format: handgrid-skin-model/1\nhue_bins: 1\nsaturation_bins: 2\n"
                  "probability:\n  - [0.5, 1.5]\n",
                  5, "outside [0, 1]");
}

TEST(SkinModelFile, AbsentFileIsNamed) {
  const auto file = fresh_dir("absent") / "none.yaml";
  try {
    read_skin_model(file);
    ADD_FAILURE() << "an absent file was read";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), file);
  }
}

}  // namespace
}  // namespace handgrid::formats
