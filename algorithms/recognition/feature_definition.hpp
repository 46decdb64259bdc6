// How the feature vector is made from both palms' positions (paper IV-V, "hand sensors"): per
// hand the smoothed velocity, acceleration and jerk, then one 0/1 activation per table zone of
// that hand — three for the right hand, two for the left (no cube vendor): five zone dimensions
// in all. Both hands' HMMs see the whole vector, as in the paper, so that holding the tower while
// the other hand assembles looks different from hovering idle beside it. Position itself is
// left out so that the models do not depend on where the workspace stands.
#pragma once

#include "algorithms/recognition/hand_side.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace handgrid::recognition {

// A world-frame box; a zone is active while the palm is inside it.
struct ZoneBox {
  std::string name;
  cv::Vec3d min_m{};
  cv::Vec3d max_m{};
  bool contains(const cv::Vec3d& p_m) const;
  // Metres from p_m to the box's surface: positive inside (to the nearest face), negative
  // outside (to the nearest point of the box).
  double signed_distance(const cv::Vec3d& p_m) const;
};

inline constexpr int kKinematicDimensions = 9;  // velocity, acceleration, jerk; x y z each

// One frame's feature vector. Its storage is inline (at most kMaxFeatureDimension values), so
// that streaming features allocates nothing per frame.
inline constexpr int kMaxFeatureDimension = 64;
using FeatureVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxFeatureDimension, 1>;

struct FeatureDefinition {
  double fps = 60.0;
  // Half-width in frames of the binomial smoothing applied before each of the three differences;
  // each stage then looks smoothing_half_width + 1 frames ahead.
  int smoothing_half_width = 2;
  // Gaps of up to this many invalid frames are bridged by linear interpolation (the tracker lost
  // the hand briefly); longer gaps hold the last position, which reads as a resting hand
  // (gap_bridge.hpp).
  int max_bridged_gap = 2;
  // Zone names per hand, in feature order; looked up by name in the run-time zone list.
  std::vector<std::string> left_zones;
  std::vector<std::string> right_zones;

  const std::vector<std::string>& zones(HandSide hand) const {
    return hand == HandSide::left ? left_zones : right_zones;
  }
  // Beyond the paper: per zone also the seconds since the palm entered it (0 outside, at most
  // zone_dwell_cap_s). Causal, so it costs no latency; it tells a hand that just arrived at the
  // tower (placing) from one that has hovered there for a while (idle).
  bool zone_dwell = false;
  double zone_dwell_cap_s = 3.0;
  // Whether a palm already inside a zone at its first position counts as having been there for
  // zone_dwell_cap_s rather than as just arrived: a stream starts with the hand wherever the
  // last one left it (between two towers, at the daemon's start), seldom in the middle of a step.
  bool zone_dwell_start_at_cap = false;
  // Beyond the paper: per zone also the metres the palm is above the lowest point it reached
  // since it entered the zone (0 outside), its height smoothed causally with the time constant
  // zone_rise_smoothing_s. A hand placing is at or near its lowest point; the hover after it has
  // risen a few centimetres. Causal like the dwell clock, and independent of where the workspace
  // stands or how high the tower has grown.
  bool zone_rise = false;
  double zone_rise_smoothing_s = 0.05;
  // Beyond the paper: with zone_soft_edge_m > 0 a zone's activation is graded across its
  // surface instead of 0/1 — 0.5 + signed distance / (2 · zone_soft_edge_m), clamped to [0, 1],
  // so 0.5 on the surface, 1 from zone_soft_edge_m inside — so that a palm resting on a zone's
  // edge under centimetre noise reads as a steady 0.5 rather than flickering between 0 and 1.
  // Only the activation dimension; the dwell clock and the rise keep the box's hard test.
  double zone_soft_edge_m = 0.0;
  // Beyond the paper: per hand one more dimension, the seconds the palm has stayed within
  // stillness_radius_m of where it settled (at most stillness_cap_s), on its position smoothed
  // causally with the time constant stillness_smoothing_s. A hand resting for seconds (on a
  // zone's edge, where the zone activation flickers, or hovering after its placing) reads as
  // still however often the dwell clock restarts; taking a part never keeps the palm in a few
  // centimetres for long. Zone-free and position-free: only displacements count. The clock
  // restarts (from 0) whenever the smoothed palm leaves the radius, around its new position;
  // at the first position it starts at the cap, as the dwell clock does with
  // zone_dwell_start_at_cap, since a stream seldom starts in the middle of a step.
  bool stillness = false;
  double stillness_radius_m = 0.03;
  double stillness_cap_s = 5.0;
  double stillness_smoothing_s = 0.1;

  int hand_dimension(HandSide hand) const {
    return kKinematicDimensions +
           static_cast<int>(zones(hand).size()) * (1 + (zone_dwell ? 1 : 0) + (zone_rise ? 1 : 0)) +
           (stillness ? 1 : 0);
  }
  // The left hand's block, then the right hand's.
  int dimension() const { return hand_dimension(HandSide::left) + hand_dimension(HandSide::right); }
  // Whether each hand's HMMs also see the other hand's block (the paper's "hand sensors" set).
  // Measured: the other hand's features cost accuracy (docs/recognition.md), so off by default.
  bool other_hand = false;
  // The rows of the whole vector a hand's HMMs observe: [observed_offset, + observed_dimension).
  int observed_offset(HandSide hand) const {
    return other_hand || hand == HandSide::left ? 0 : hand_dimension(HandSide::left);
  }
  int observed_dimension(HandSide hand) const {
    return other_hand ? dimension() : hand_dimension(hand);
  }
  // Frames between a position entering the extractor and its feature leaving it.
  int lookahead_frames() const { return max_bridged_gap + 3 * (smoothing_half_width + 1); }
  // Names of the dimensions, for the model file: left_velocity_x ... right_in_tower.
  std::vector<std::string> dimension_names() const;
};

// The paper's: right hand cube_vendor, bolt_box, tower; left hand bolt_box, tower.
FeatureDefinition default_feature_definition();

}  // namespace handgrid::recognition
