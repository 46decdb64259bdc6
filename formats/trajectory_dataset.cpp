// handgrid-trajectories/1. The subject comes from the file name because cross-validation splits
// by subject, so a name without '_' is rejected rather than guessed at.
#include "formats/trajectory_dataset.hpp"

#include "formats/csv_line.hpp"
#include "formats/csv_table.hpp"
#include "formats/format_error.hpp"
#include "formats/number_text.hpp"
#include "formats/text_file.hpp"
#include "formats/yaml_fields.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace handgrid::formats {
namespace {

constexpr std::string_view kDatasetFormat = "handgrid-trajectories/1";
constexpr std::string_view kDatasetFile = "dataset.yaml";
constexpr std::array<std::string_view, 9> kColumns = {"t_us",    "left_x",      "left_y",
                                                      "left_z",  "right_x",     "right_y",
                                                      "right_z", "left_action", "right_action"};

struct SequenceName {
  std::string subject;
  std::string sequence;
};

SequenceName split_name(const std::filesystem::path& csv_file) {
  const std::string stem = csv_file.stem().string();
  const std::size_t underscore = stem.find('_');
  if (underscore == std::string::npos || underscore == 0 || underscore + 1 == stem.size()) {
    throw FormatError(csv_file, 0,
                      "is not named <subject>_<sequence>.csv (expected a subject, '_' and a "
                      "sequence name)");
  }
  return {stem.substr(0, underscore), stem.substr(underscore + 1)};
}

YAML::Emitter& emit_corner(YAML::Emitter& yaml, const cv::Vec3d& corner_m) {
  yaml << YAML::Flow << YAML::BeginSeq;
  for (int axis = 0; axis < 3; ++axis) yaml << format_shortest(corner_m[axis]);
  return yaml << YAML::EndSeq;
}

}  // namespace

TrajectoryDataset TrajectoryDataset::open(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    throw FormatError(dir, 0, "is not a directory (expected a handgrid-trajectories/1 directory)");
  }
  TrajectoryDataset dataset;
  dataset.dir_ = dir;

  const std::filesystem::path yaml_file = dir / kDatasetFile;
  const YamlMap root = YamlMap::load(yaml_file, "a handgrid-trajectories/1 dataset.yaml");
  const std::string format = root.text("format", kDatasetFormat);
  if (format != kDatasetFormat) {
    root.fail(root.required("format", ""), "format '" + format + "' is not supported (expected " +
                                               std::string(kDatasetFormat) + ")");
  }
  dataset.info_.fps = root.positive_integer("fps", "the sample rate in Hz");
  dataset.info_.zones = read_zones(yaml_file);

  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(dir, error)) {
    if (entry.is_regular_file(error) && entry.path().extension() == ".csv") {
      split_name(entry.path());
      dataset.files_.push_back(entry.path());
    }
  }
  if (error) throw FormatError(dir, 0, "cannot be listed: " + error.message());
  std::sort(dataset.files_.begin(), dataset.files_.end());
  return dataset;
}

std::vector<std::string> TrajectoryDataset::subjects() const {
  std::set<std::string> subjects;
  for (const std::filesystem::path& file : files_) subjects.insert(split_name(file).subject);
  return {subjects.begin(), subjects.end()};
}

TrajectorySequence TrajectoryDataset::read(const std::filesystem::path& csv_file) const {
  // A bare file name is taken to be one of this dataset's files.
  return read_trajectory(csv_file.has_parent_path() ? csv_file : dir_ / csv_file);
}

TrajectorySequence read_trajectory(const std::filesystem::path& csv_file) {
  SequenceName name = split_name(csv_file);
  TrajectorySequence sequence{std::move(name.subject), std::move(name.sequence), {}};
  const CsvTable table(csv_file, kColumns);
  IncreasingColumn times("monotonic sample times");
  for (const CsvRow& row : table.rows()) {
    const CsvFields fields(table, row);
    TrajectorySample sample;
    sample.t_us = fields.integer(0, "microseconds as an integer");
    times.check(fields, 0, sample.t_us);
    sample.left_m = fields.position_m(1);
    sample.right_m = fields.position_m(4);
    sample.left_action = fields.action(7);
    sample.right_action = fields.action(8);
    sequence.samples.push_back(sample);
  }
  return sequence;
}

void write_trajectory(const std::filesystem::path& dir, const TrajectorySequence& sequence) {
  if (sequence.subject.empty() || sequence.subject.find('_') != std::string::npos ||
      sequence.sequence.empty()) {
    throw std::invalid_argument("write_trajectory: subject '" + sequence.subject +
                                "' must be non-empty without '_' and sequence '" +
                                sequence.sequence + "' non-empty");
  }
  const std::filesystem::path file = dir / (sequence.subject + "_" + sequence.sequence + ".csv");
  std::ofstream out = create_text_file(file);
  out << CsvLine::header(kColumns) << '\n';
  for (const TrajectorySample& sample : sequence.samples) {
    out << CsvLine()
               .integer(sample.t_us)
               .position_m(sample.left_m)
               .position_m(sample.right_m)
               .text(action_name(sample.left_action))
               .text(action_name(sample.right_action))
               .str()
        << '\n';
  }
  finish_text_file(out, file);
}

void write_dataset_yaml(const std::filesystem::path& dir, const TrajectoryDatasetInfo& info) {
  YAML::Emitter yaml;
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "format" << YAML::Value << std::string(kDatasetFormat);
  yaml << YAML::Key << "fps" << YAML::Value << info.fps;
  yaml << YAML::Key << "zones" << YAML::Value << YAML::BeginSeq;
  for (const Zone& zone : info.zones) {
    yaml << YAML::Flow << YAML::BeginMap;
    yaml << YAML::Key << "name" << YAML::Value << zone.name;
    yaml << YAML::Key << "min" << YAML::Value;
    emit_corner(yaml, zone.min_m);
    yaml << YAML::Key << "max" << YAML::Value;
    emit_corner(yaml, zone.max_m);
    yaml << YAML::EndMap;
  }
  yaml << YAML::EndSeq << YAML::EndMap;

  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw FormatError(dir, 0, "cannot be created: " + error.message());
  const std::filesystem::path file = dir / kDatasetFile;
  std::ofstream out = create_text_file(file);
  out << yaml.c_str() << '\n';
  finish_text_file(out, file);
}

}  // namespace handgrid::formats
