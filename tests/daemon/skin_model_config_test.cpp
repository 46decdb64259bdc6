// tracker.skin_model: the daemon's tracker uses the model file the configuration names (relative
// to the configuration file), and a file it cannot use stops it with the file's name.
#include "daemon/daemon_setup.hpp"
#include "formats/format_error.hpp"
#include "formats/skin_model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace handgrid::daemon {
namespace {

namespace fs = std::filesystem;

class SkinModelConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / "skin_model_config";
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "models");
    config_file_ = dir_ / "handgrid.yaml";
    std::ofstream(config_file_) << "tracker:\n  skin_model: models/bench.skin.yaml\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path model_file() const { return dir_ / "models" / "bench.skin.yaml"; }

  // What skin_model_from throws for the configuration, or "" when it does not throw.
  std::string load_error() const {
    try {
      skin_model_from(load_config(config_file_));
    } catch (const formats::FormatError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_, config_file_;
};

TEST_F(SkinModelConfig, TheNamedFileIsLoadedRelativeToTheConfiguration) {
  // 3 x 4 bins, skin only in hue bin 1, saturation bin 2: nothing like the built-in 30 x 32.
  std::vector<float> probability(12, 0.f);
  probability[1 * 4 + 2] = 0.75f;
  formats::write_skin_model(model_file(), tracker::SkinModel(3, 4, probability), "test");

  const DaemonConfig config = load_config(config_file_);
  EXPECT_EQ(fs::weakly_canonical(config.skin_model), fs::weakly_canonical(model_file()));
  const tracker::SkinModel model = skin_model_from(config);
  ASSERT_EQ(model.hue_bins(), 3);
  ASSERT_EQ(model.saturation_bins(), 4);
  for (int h = 0; h < 3; ++h) {
    for (int s = 0; s < 4; ++s) {
      EXPECT_FLOAT_EQ(model.bin_probability(h, s), h == 1 && s == 2 ? 0.75f : 0.f)
          << "bin " << h << "," << s;
    }
  }
}

TEST_F(SkinModelConfig, WithoutTheKeyTheBuiltInModelIsUsed) {
  std::ofstream(config_file_) << "tracker:\n  cell_prior: 0.05\n";
  const tracker::SkinModel model = skin_model_from(load_config(config_file_));
  EXPECT_EQ(model.hue_bins(), tracker::SkinModel::kDefaultHueBins);
  EXPECT_EQ(model.saturation_bins(), tracker::SkinModel::kDefaultSaturationBins);
}

TEST_F(SkinModelConfig, AMissingFileIsAnErrorNamingIt) {
  const std::string error = load_error();
  EXPECT_NE(error.find(model_file().filename().string()), std::string::npos) << error;
}

TEST_F(SkinModelConfig, AFileThatIsNoSkinModelIsAnErrorNamingIt) {
  std::ofstream(model_file()) << "format: handgrid-skin-model/1\nhue_bins: many\n";
  const std::string error = load_error();
  EXPECT_NE(error.find(model_file().filename().string()), std::string::npos) << error;
}

TEST_F(SkinModelConfig, AnotherFileFormatIsAnErrorNamingIt) {
  std::ofstream(model_file()) << "format: handgrid-recording/1\nfps: 60\n";
  const std::string error = load_error();
  EXPECT_NE(error.find(model_file().filename().string()), std::string::npos) << error;
}

}  // namespace
}  // namespace handgrid::daemon
