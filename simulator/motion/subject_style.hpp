// How one simulated subject moves: the per-person habits that make subjects differ the way the
// paper's 25 participants did (pace, path shape, precision, use of the right hand for bolts, what
// the free hand does).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace handgrid::sim {

struct SubjectStyle {
  int index = 0;                       // 1-based subject number (s01 = 1)
  double speed_factor = 1.0;           // > 1 faster; divides every movement and dwell duration
  double movement_time_sd_log = 0.12;  // movement-to-movement variation of durations

  double reach_lift_m = 0.04;         // how high an empty hand rises over a transport
  double carry_extra_lift_m = 0.03;   // extra rise when carrying a part
  double path_bow = 0.06;             // sideways bow of a transport, fraction of its length
  double endpoint_scatter_m = 0.015;  // where on the slide / in the box the hand ends up

  double cube_grasp_s = 0.40;        // dwell while closing the hand on a cube (at speed 1)
  double bolt_grasp_s = 0.50;        // picking a bolt out of the box takes longer
  double assemble_slowness = 1.0;    // stretches the fine motion at the tower
  double assemble_jitter_m = 0.010;  // amplitude of the placement adjustments
  double pause_mean_s = 0.25;        // hesitation before starting a take
  double tower_pause_s = 3.0;        // idle time before starting a tower

  double right_bolt_probability = 0.15;    // a bolt is taken by the right hand
  double steady_cube_probability = 0.4;    // the left hand holds the tower while a cube goes on
  double steady_bolt_probability = 0.15;   // the right hand holds the tower during a bolt
  double return_to_rest_gap_s = 2.0;       // free time after which a hand goes back to rest
  double idle_drift_m = 0.006;             // wander of a resting hand
  double leave_volume_probability = 0.05;  // per long rest: the hand is pulled back off the desk

  cv::Vec3d left_rest_offset_m{};
  cv::Vec3d right_rest_offset_m{};
  double left_yaw_habit_rad = -0.3;  // fingers turned inwards at rest
  double right_yaw_habit_rad = 0.3;
  double yaw_follow = 0.5;   // how far the hand turns toward where it is going
  double tremor_m = 0.0012;  // rms of the physiological tremor per axis
};

// Deterministic for (seed, index); different indices give independent subjects.
SubjectStyle sample_subject(std::uint64_t seed, int index);

}  // namespace handgrid::sim
