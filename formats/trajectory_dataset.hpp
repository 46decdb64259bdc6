// handgrid-trajectories/1: dataset.yaml plus one <subject>_<sequence>.csv per tower (formats.md).
#pragma once

#include "algorithms/core/action.hpp"
#include "formats/zones_file.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::formats {

struct TrajectorySample {
  std::int64_t t_us = 0;
  cv::Vec3d left_m{};
  cv::Vec3d right_m{};
  Action left_action = Action::idle;
  Action right_action = Action::idle;
};

struct TrajectorySequence {
  std::string subject;   // file name before the first '_'
  std::string sequence;  // the rest of the stem
  std::vector<TrajectorySample> samples;
};

struct TrajectoryDatasetInfo {
  int fps = 60;
  std::vector<Zone> zones;
};

// Reads dataset.yaml and the names of its CSV files, sorted; sequences are read on demand so that
// a large dataset is not held in memory at once.
class TrajectoryDataset {
 public:
  static TrajectoryDataset open(const std::filesystem::path& dir);

  const TrajectoryDatasetInfo& info() const { return info_; }
  const std::vector<std::filesystem::path>& files() const { return files_; }
  std::vector<std::string> subjects() const;  // sorted, unique
  TrajectorySequence read(const std::filesystem::path& csv_file) const;

 private:
  std::filesystem::path dir_;
  TrajectoryDatasetInfo info_;
  std::vector<std::filesystem::path> files_;
};

void write_dataset_yaml(const std::filesystem::path& dir, const TrajectoryDatasetInfo& info);
void write_trajectory(const std::filesystem::path& dir, const TrajectorySequence& sequence);
TrajectorySequence read_trajectory(const std::filesystem::path& csv_file);

}  // namespace handgrid::formats
