// Sampling subjects: each habit uniform over a range that keeps the task plausible.
#include "simulator/motion/subject_style.hpp"

#include "simulator/motion/random_source.hpp"

namespace handgrid::sim {

SubjectStyle sample_subject(std::uint64_t seed, int index) {
  RandomSource random(mix_seed(seed, 0x5000u + static_cast<std::uint64_t>(index)));
  SubjectStyle style;
  style.index = index;
  style.speed_factor = random.uniform(0.7, 1.4);
  style.movement_time_sd_log = random.uniform(0.06, 0.16);
  style.reach_lift_m = random.uniform(0.02, 0.07);
  style.carry_extra_lift_m = random.uniform(0.015, 0.05);
  style.path_bow = random.uniform(-0.04, 0.14);
  style.endpoint_scatter_m = random.uniform(0.008, 0.025);
  style.cube_grasp_s = random.uniform(0.28, 0.55);
  style.bolt_grasp_s = random.uniform(0.35, 0.70);
  style.assemble_slowness = random.uniform(0.8, 1.35);
  style.assemble_jitter_m = random.uniform(0.005, 0.014);
  style.pause_mean_s = random.uniform(0.05, 0.5);
  style.tower_pause_s = random.uniform(1.5, 4.5);
  style.right_bolt_probability = random.chance(0.3) ? 0.0 : random.uniform(0.05, 0.4);
  style.steady_cube_probability = random.uniform(0.0, 0.85);
  style.steady_bolt_probability = random.uniform(0.0, 0.3);
  style.return_to_rest_gap_s = random.uniform(1.0, 4.0);
  style.idle_drift_m = random.uniform(0.003, 0.012);
  style.leave_volume_probability = random.chance(0.5) ? 0.0 : random.uniform(0.03, 0.2);
  const auto rest_offset = [&random] {
    return cv::Vec3d(random.uniform(-0.04, 0.04), random.uniform(0.0, 0.04),
                     random.uniform(0.0, 0.02));
  };
  style.left_rest_offset_m = rest_offset();
  style.right_rest_offset_m = rest_offset();
  style.left_yaw_habit_rad = random.uniform(-0.5, -0.05);
  style.right_yaw_habit_rad = random.uniform(0.05, 0.5);
  style.yaw_follow = random.uniform(0.3, 0.7);
  style.tremor_m = random.uniform(0.0008, 0.0018);
  return style;
}

}  // namespace handgrid::sim
