#include "algorithms/recognition/hand_features.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handgrid::recognition {

HandFeatureStream::HandFeatureStream(const FeatureDefinition& definition, HandSide hand,
                                     std::vector<ZoneBox> zones)
    : dimension_(definition.hand_dimension(hand)),
      zone_dwell_(definition.zone_dwell),
      dwell_cap_frames_(definition.zone_dwell_cap_s * definition.fps),
      fps_(definition.fps),
      zones_(std::move(zones)),
      frames_in_zone_(zones_.size(), 0.0),
      dwell_start_at_cap_(definition.zone_dwell_start_at_cap),
      zone_rise_(definition.zone_rise),
      rise_keep_(definition.zone_rise_smoothing_s > 0.0
                     ? std::exp(-1.0 / (definition.fps * definition.zone_rise_smoothing_s))
                     : 0.0),
      lowest_z_in_zone_m_(zones_.size()),
      rise_in_zone_m_(zones_.size(), 0.0),
      soft_edge_m_(definition.zone_soft_edge_m),
      stillness_(definition.stillness),
      still_radius_m_(definition.stillness_radius_m),
      still_cap_frames_(definition.stillness_cap_s * definition.fps),
      still_keep_(definition.stillness_smoothing_s > 0.0
                      ? std::exp(-1.0 / (definition.fps * definition.stillness_smoothing_s))
                      : 0.0),
      bridge_(definition.max_bridged_gap),
      velocity_(smoothed_derivative_weights(definition.smoothing_half_width, definition.fps)),
      acceleration_(smoothed_derivative_weights(definition.smoothing_half_width, definition.fps)),
      jerk_(smoothed_derivative_weights(definition.smoothing_half_width, definition.fps)) {
  if (zones_.size() != definition.zones(hand).size()) {
    throw std::invalid_argument("HandFeatureStream: one zone box per feature zone expected");
  }
}

void HandFeatureStream::update_rise(const cv::Vec3d& p_m) {
  smoothed_z_m_ =
      smoothed_z_m_ ? rise_keep_ * *smoothed_z_m_ + (1.0 - rise_keep_) * p_m[2] : p_m[2];
  for (std::size_t z = 0; z < zones_.size(); ++z) {
    std::optional<double>& lowest = lowest_z_in_zone_m_[z];
    if (!zones_[z].contains(p_m)) {
      lowest.reset();
      rise_in_zone_m_[z] = 0.0;
      continue;
    }
    lowest = lowest ? std::min(*lowest, *smoothed_z_m_) : *smoothed_z_m_;
    rise_in_zone_m_[z] = *smoothed_z_m_ - *lowest;
  }
}

void HandFeatureStream::update_stillness(const cv::Vec3d& p_m) {
  if (!still_smoothed_m_) {
    still_smoothed_m_ = p_m;
    still_anchor_m_ = p_m;
    still_frames_ = still_cap_frames_;
    return;
  }
  *still_smoothed_m_ = still_keep_ * *still_smoothed_m_ + (1.0 - still_keep_) * p_m;
  if (cv::norm(*still_smoothed_m_ - still_anchor_m_) > still_radius_m_) {
    still_anchor_m_ = *still_smoothed_m_;
    still_frames_ = 0.0;
  } else {
    still_frames_ = std::min(still_frames_ + 1.0, still_cap_frames_);
  }
}

void HandFeatureStream::drain(std::vector<FeatureVector>& out, bool finishing) {
  std::vector<cv::Vec3d>& v = stage_v_;
  std::vector<cv::Vec3d>& a = stage_a_;
  std::vector<cv::Vec3d>& j = stage_j_;
  v.clear();
  a.clear();
  j.clear();
  for (const cv::Vec3d& p : bridged_) {
    positions_.push_back(p);
    const bool first = !seen_position_;
    seen_position_ = true;
    for (std::size_t z = 0; z < zones_.size(); ++z) {
      if (!zones_[z].contains(p)) {
        frames_in_zone_[z] = 0.0;
      } else if (first && dwell_start_at_cap_) {
        frames_in_zone_[z] = dwell_cap_frames_;
      } else {
        frames_in_zone_[z] = std::min(frames_in_zone_[z] + 1.0, dwell_cap_frames_);
      }
    }
    dwell_frames_.push_slot() = frames_in_zone_;
    update_rise(p);
    rises_m_.push_slot() = rise_in_zone_m_;
    update_stillness(p);
    still_frames_queue_.push_back(still_frames_);
    velocity_.push(p, v);
  }
  if (finishing) velocity_.finish(v);
  for (const cv::Vec3d& x : v) {
    velocities_.push_back(x);
    acceleration_.push(x, a);
  }
  if (finishing) acceleration_.finish(a);
  for (const cv::Vec3d& x : a) {
    accelerations_.push_back(x);
    jerk_.push(x, j);
  }
  if (finishing) jerk_.finish(j);
  for (const cv::Vec3d& x : j) {
    FeatureVector f(dimension_);
    for (int i = 0; i < 3; ++i) {
      f[i] = velocities_.front()[i];
      f[3 + i] = accelerations_.front()[i];
      f[6 + i] = x[i];
    }
    for (std::size_t z = 0; z < zones_.size(); ++z) {
      f[9 + static_cast<int>(z)] =
          soft_edge_m_ > 0.0 ? std::clamp(0.5 + zones_[z].signed_distance(positions_.front()) /
                                                    (2.0 * soft_edge_m_),
                                          0.0, 1.0)
                             : (zones_[z].contains(positions_.front()) ? 1.0 : 0.0);
      if (zone_dwell_) {
        f[9 + static_cast<int>(zones_.size() + z)] = dwell_frames_.front()[z] / fps_;
      }
      if (zone_rise_) {
        const int first = 9 + static_cast<int>(zones_.size()) * (zone_dwell_ ? 2 : 1);
        f[first + static_cast<int>(z)] = rises_m_.front()[z];
      }
    }
    if (stillness_) f[dimension_ - 1] = still_frames_queue_.front() / fps_;
    out.push_back(f);
    still_frames_queue_.pop_front();
    positions_.pop_front();
    dwell_frames_.pop_front();
    rises_m_.pop_front();
    velocities_.pop_front();
    accelerations_.pop_front();
  }
}

void HandFeatureStream::push(const std::optional<cv::Vec3d>& position_m,
                             std::vector<FeatureVector>& out) {
  bridged_.clear();
  bridge_.push(position_m, bridged_);
  drain(out, false);
}

void HandFeatureStream::finish(std::vector<FeatureVector>& out) {
  bridged_.clear();
  bridge_.finish(bridged_);
  drain(out, true);
}

std::vector<ZoneBox> zones_named(const std::vector<std::string>& names,
                                 const std::vector<ZoneBox>& workspace_zones) {
  std::vector<ZoneBox> picked;
  for (const std::string& name : names) {
    bool found = false;
    for (const ZoneBox& z : workspace_zones) {
      if (z.name == name) {
        picked.push_back(z);
        found = true;
        break;
      }
    }
    if (!found) throw std::invalid_argument("no zone named '" + name + "' in the zone list");
  }
  return picked;
}

}  // namespace handgrid::recognition
