// handgrid-skin-model/1: format, binning and the hue-major probability rows.
#include "formats/skin_model_file.hpp"

#include "formats/format_error.hpp"
#include "formats/text_file.hpp"
#include "formats/yaml_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <system_error>

namespace handgrid::formats {
namespace {

constexpr std::string_view kExpectedFile =
    "a handgrid-skin-model/1 file with hue_bins, saturation_bins and probability rows";
constexpr std::string_view kRowsExpected =
    "probability: a list of hue_bins rows of saturation_bins numbers in [0, 1]";

}  // namespace

void write_skin_model(const std::filesystem::path& file, const tracker::SkinModel& model,
                      const std::string& source) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << std::string(kSkinModelFormat);
  out << YAML::Key << "source" << YAML::Value << source;
  out << YAML::Key << "hue_bins" << YAML::Value << model.hue_bins();
  out << YAML::Key << "saturation_bins" << YAML::Value << model.saturation_bins();
  out << YAML::Key << "probability" << YAML::Value << YAML::BeginSeq;
  for (int h = 0; h < model.hue_bins(); ++h) {
    out << YAML::Flow << YAML::BeginSeq;
    for (int s = 0; s < model.saturation_bins(); ++s) out << model.bin_probability(h, s);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq << YAML::EndMap;

  std::filesystem::path temporary = file;
  temporary += ".partial";
  std::ofstream stream = create_text_file(temporary);
  stream << out.c_str() << "\n";
  finish_text_file(stream, temporary);
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw FormatError(file, 0,
                      "cannot replace it with the new skin model (" + error.message() +
                          "); check the folder is writable");
  }
}

tracker::SkinModel read_skin_model(const std::filesystem::path& file) {
  const YamlMap root = YamlMap::load(file, kExpectedFile);
  const std::string format = root.text("format", kSkinModelFormat);
  if (format != kSkinModelFormat) {
    root.fail(root.required("format", ""), "format '" + format + "' is not supported (expected " +
                                               std::string(kSkinModelFormat) + ")");
  }
  const int hue_bins = root.positive_integer("hue_bins", "the number of hue bins, 1..180");
  const int saturation_bins =
      root.positive_integer("saturation_bins", "the number of saturation bins, 1..256");
  if (hue_bins > 180) root.fail(root.required("hue_bins", ""), "hue_bins is above 180");
  if (saturation_bins > 256) {
    root.fail(root.required("saturation_bins", ""), "saturation_bins is above 256");
  }
  const YAML::Node rows = root.required("probability", kRowsExpected);
  if (!rows.IsSequence() || static_cast<int>(rows.size()) != hue_bins) {
    root.fail(rows, "probability does not have hue_bins rows (expected " +
                        std::string(kRowsExpected) + ")");
  }
  std::vector<float> probability;
  probability.reserve(static_cast<std::size_t>(hue_bins) * saturation_bins);
  for (const YAML::Node& row : rows) {
    if (!row.IsSequence() || static_cast<int>(row.size()) != saturation_bins) {
      root.fail(row, "a probability row does not have saturation_bins numbers");
    }
    for (const YAML::Node& value : row) {
      const double p = yaml_finite_number(value, "probability", file, kRowsExpected);
      if (p < 0.0 || p > 1.0) root.fail(value, "a probability is outside [0, 1]");
      probability.push_back(static_cast<float>(p));
    }
  }
  return tracker::SkinModel(hue_bins, saturation_bins, std::move(probability));
}

}  // namespace handgrid::formats
