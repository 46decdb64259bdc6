// One hand's block of the feature vector (feature_definition.hpp) as a stream: positions in,
// features out lookahead_frames() later.
#pragma once

#include "algorithms/recognition/centred_filter.hpp"
#include "algorithms/recognition/feature_definition.hpp"
#include "algorithms/recognition/gap_bridge.hpp"
#include "algorithms/recognition/ring_queue.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::recognition {

class HandFeatureStream {
 public:
  // zones[i] is the box of definition.zones(hand)[i] in the run-time workspace.
  HandFeatureStream(const FeatureDefinition& definition, HandSide hand, std::vector<ZoneBox> zones);

  // position_m is empty for a frame where the tracker has no hand. Completed feature vectors
  // (hand_dimension(hand) rows) are appended to out, in frame order.
  void push(const std::optional<cv::Vec3d>& position_m, std::vector<FeatureVector>& out);
  void finish(std::vector<FeatureVector>& out);

 private:
  void drain(std::vector<FeatureVector>& out, bool finishing);
  void update_rise(const cv::Vec3d& p_m);
  void update_stillness(const cv::Vec3d& p_m);

  int dimension_;
  bool zone_dwell_;
  double dwell_cap_frames_;
  double fps_;
  std::vector<ZoneBox> zones_;
  std::vector<double> frames_in_zone_;  // of the newest bridged position
  bool dwell_start_at_cap_;
  bool seen_position_ = false;
  bool zone_rise_;
  double rise_keep_;  // weight of the previous smoothed height, exp(-1 / (fps · time constant))
  std::optional<double> smoothed_z_m_;
  std::vector<std::optional<double>> lowest_z_in_zone_m_;  // empty outside the zone
  std::vector<double> rise_in_zone_m_;
  double soft_edge_m_;
  bool stillness_;
  double still_radius_m_;
  double still_cap_frames_;
  double still_keep_;  // as rise_keep_, for the stillness clock's smoothed position
  std::optional<cv::Vec3d> still_smoothed_m_;
  cv::Vec3d still_anchor_m_{};
  double still_frames_ = 0.0;  // of the newest bridged position
  GapBridge bridge_;
  CentredFilter velocity_;
  CentredFilter acceleration_;
  CentredFilter jerk_;
  // Per frame not yet complete: bridged position, then velocity and acceleration when known.
  RingQueue<cv::Vec3d> positions_;
  RingQueue<std::vector<double>> dwell_frames_;
  RingQueue<std::vector<double>> rises_m_;
  RingQueue<double> still_frames_queue_;
  RingQueue<cv::Vec3d> velocities_;
  RingQueue<cv::Vec3d> accelerations_;
  // Each stage's output of the frame being pushed, kept so that their capacity is reused.
  std::vector<cv::Vec3d> bridged_, stage_v_, stage_a_, stage_j_;
};

// Picks the boxes named by `names`; throws std::invalid_argument naming a missing one.
std::vector<ZoneBox> zones_named(const std::vector<std::string>& names,
                                 const std::vector<ZoneBox>& workspace_zones);

}  // namespace handgrid::recognition
