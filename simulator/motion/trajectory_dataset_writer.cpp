// Simulating subjects and writing their towers through the formats library.
#include "simulator/motion/trajectory_dataset_writer.hpp"

#include "formats/trajectory_dataset.hpp"
#include "simulator/motion/random_source.hpp"
#include "simulator/motion/subject_style.hpp"
#include "simulator/motion/tracker_noise.hpp"
#include "simulator/motion/worker_motion.hpp"
#include "simulator/workbench_layout.hpp"

#include <cstdio>
#include <string>

namespace handgrid::sim {
namespace {

std::string subject_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "s%02d", index);
  return name;
}

formats::Zone zone(const char* name, const Box& box) { return {name, box.min_m, box.max_m}; }

std::vector<cv::Vec3d> palm_track(const std::vector<WorkerFrame>& frames, bool left) {
  std::vector<cv::Vec3d> track;
  track.reserve(frames.size());
  for (const WorkerFrame& frame : frames)
    track.push_back(left ? frame.left.palm_m : frame.right.palm_m);
  return track;
}

}  // namespace

std::vector<formats::TrajectorySequence> subject_trajectories(int subject, int towers,
                                                              std::uint64_t seed) {
  const WorkbenchLayout layout;
  const SubjectStyle style = sample_subject(seed, subject);
  const std::uint64_t subject_seed = mix_seed(seed, 0x10000u + static_cast<std::uint64_t>(subject));
  const TrackerNoiseOptions noise;
  std::vector<formats::TrajectorySequence> sequences;
  const auto towers_frames =
      simulate_tower_sequences(layout, style, towers, kTrajectoryDatasetFps, subject_seed);
  for (std::size_t tower = 0; tower < towers_frames.size(); ++tower) {
    const std::vector<WorkerFrame>& frames = towers_frames[tower];
    const std::uint64_t noise_seed = mix_seed(subject_seed, tower);
    const auto left = add_tracker_noise(palm_track(frames, true), kTrajectoryDatasetFps, noise,
                                        mix_seed(noise_seed, 0));
    const auto right = add_tracker_noise(palm_track(frames, false), kTrajectoryDatasetFps, noise,
                                         mix_seed(noise_seed, 1));
    formats::TrajectorySequence& sequence = sequences.emplace_back();
    sequence.subject = subject_name(subject);
    sequence.sequence = "t" + std::to_string(tower + 1);
    sequence.samples.reserve(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      sequence.samples.push_back(
          {frames[i].t_us, left[i], right[i], frames[i].left_action, frames[i].right_action});
    }
  }
  return sequences;
}

void write_trajectory_dataset(const std::filesystem::path& out_dir, int subjects, int towers,
                              std::uint64_t seed,
                              const std::function<void(int done, int total)>& progress) {
  const WorkbenchLayout layout;
  std::filesystem::create_directories(out_dir);
  formats::TrajectoryDatasetInfo info;
  info.fps = static_cast<int>(kTrajectoryDatasetFps);
  info.zones = {zone("cube_vendor", layout.cube_vendor_zone),
                zone("bolt_box", layout.bolt_box_zone), zone("tower", layout.tower_zone)};
  formats::write_dataset_yaml(out_dir, info);

  const int total = subjects * towers;
  int done = 0;
  for (int subject = 1; subject <= subjects; ++subject) {
    // One subject at a time keeps memory to one subject's towers.
    for (const formats::TrajectorySequence& sequence :
         subject_trajectories(subject, towers, seed)) {
      formats::write_trajectory(out_dir, sequence);
      ++done;
      if (progress) progress(done, total);
    }
  }
}

}  // namespace handgrid::sim
