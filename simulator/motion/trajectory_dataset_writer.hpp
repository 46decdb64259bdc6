// Generates a labelled handgrid-trajectories/1 dataset (formats.md) from simulated subjects: one
// sequence per tower, positions with tracker-like noise (tracker_noise.hpp), true labels.
#pragma once

#include "formats/trajectory_dataset.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

namespace handgrid::sim {

inline constexpr double kTrajectoryDatasetFps = 60.0;

// One subject's towers exactly as write_trajectory_dataset writes them (subject is 1-based).
std::vector<formats::TrajectorySequence> subject_trajectories(int subject, int towers,
                                                              std::uint64_t seed);

// Subjects s01, s02, ... (sample_subject(seed, i)), sequences <subject>_t1.csv ... per tower;
// dataset.yaml with fps 60 and the layout's cube_vendor, bolt_box and tower zones. progress
// (may be empty) is called after each written sequence.
void write_trajectory_dataset(const std::filesystem::path& out_dir, int subjects, int towers,
                              std::uint64_t seed,
                              const std::function<void(int done, int total)>& progress);

}  // namespace handgrid::sim
