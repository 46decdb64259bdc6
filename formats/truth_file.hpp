// truth.csv: ground-truth palm centres and actions per frame pair (formats.md).
#pragma once

#include "algorithms/core/action.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace handgrid::formats {

struct TruthRow {
  std::int64_t frame = 0;
  std::int64_t t_us = 0;
  std::optional<cv::Vec3d> left_m;  // empty when the hand is absent
  std::optional<cv::Vec3d> right_m;
  Action left_action = Action::idle;
  Action right_action = Action::idle;
};

std::vector<TruthRow> read_truth(const std::filesystem::path& file);
void write_truth(const std::filesystem::path& file, const std::vector<TruthRow>& rows);

// The header and one row of truth.csv without line end, for writers that stream rows.
std::string truth_csv_header();
std::string truth_csv_line(const TruthRow& row);

}  // namespace handgrid::formats
