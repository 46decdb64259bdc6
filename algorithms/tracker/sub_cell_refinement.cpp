// Local lattice search of the hand cube likelihood.
#include "algorithms/tracker/sub_cell_refinement.hpp"

#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::tracker {
namespace {

// Offsets of a cubic lattice of `step_m` spacing covering [-radius_m, radius_m] per axis.
std::vector<cv::Vec3d> lattice(double radius_m, double step_m) {
  const int half = static_cast<int>(std::lround(radius_m / step_m));
  std::vector<cv::Vec3d> offsets;
  for (int i = -half; i <= half; ++i) {
    for (int j = -half; j <= half; ++j) {
      for (int k = -half; k <= half; ++k) offsets.push_back(step_m * cv::Vec3d(i, j, k));
    }
  }
  return offsets;
}

}  // namespace

SubCellRefinement::SubCellRefinement(const RigCalibration& rig, const GridSpec& grid,
                                     int scale_level, int min_cameras_seeing,
                                     const SubCellRefinementConfig& config)
    : min_cameras_seeing_(std::min<int>(min_cameras_seeing, static_cast<int>(rig.cameras.size()))),
      config_(config),
      search_offsets_m_(lattice(config.search_radius_m, config.search_step_m)),
      fine_offsets_m_(lattice(config.fine_radius_m, config.fine_step_m)),
      search_likelihood_(search_offsets_m_.size()),
      fine_likelihood_(fine_offsets_m_.size()) {
  const cv::Size full_size_px(rig.image_width, rig.image_height);
  projections_.reserve(rig.cameras.size());
  for (const CameraCalibration& camera : rig.cameras) {
    projections_.emplace_back(camera, grid.hand_cube_m, full_size_px, scale_level);
  }
  // A palm centre cannot be below the desk or far outside the volume; without this limit the
  // search can follow a camera ray through the hand down under the desk top.
  reachable_ = grid;
  reachable_.origin_m -= cv::Vec3d::all(config.volume_margin_m);
  reachable_.size_m += cv::Vec3d::all(2.0 * config.volume_margin_m);
  reachable_.origin_m[2] = grid.origin_m[2];
  reachable_.size_m[2] = grid.size_m[2] + config.volume_margin_m;
}

float SubCellRefinement::likelihood_at(const cv::Vec3d& centre_m,
                                       const std::vector<cv::Mat>& mask_integrals) const {
  float product = 1.f;
  int seeing = 0;
  for (std::size_t c = 0; c < projections_.size(); ++c) {
    const auto r = projections_[c](centre_m);
    if (!r) continue;
    ++seeing;
    const int skin_px = skin_pixel_count(mask_integrals[c], *r);
    // No skin in one view makes the product 0 whatever the others see: the rest of the cubes
    // need not be projected.
    if (skin_px == 0) return 0.f;
    product *= static_cast<float>(skin_px) / r->area_px;
  }
  return seeing >= min_cameras_seeing_ && seeing > 0 ? product : 0.f;
}

RefinedHand SubCellRefinement::refine(const cv::Vec3d& start_m,
                                      const std::vector<cv::Mat>& mask_integrals,
                                      const std::optional<cv::Vec3d>& own_m,
                                      const std::optional<cv::Vec3d>& other_m,
                                      const std::optional<cv::Vec3d>& shoulder_m,
                                      const std::optional<cv::Vec3d>& other_hand_m) {
  auto eligible = [&](const cv::Vec3d& p) {
    if (!reachable_.contains(p)) return false;
    return !own_m || !other_m ||
           cv::norm(p - *own_m, cv::NORM_L2SQR) <= cv::norm(p - *other_m, cv::NORM_L2SQR);
  };
  // Where the hands touch, one arm's skin goes on into the other hand.
  auto nearer_other_hand = [&](const cv::Vec3d& p) {
    return other_hand_m && cv::norm(p - *other_hand_m) < cv::norm(p - start_m);
  };
  auto from_shoulder_m = [&](const cv::Vec3d& p) {
    return shoulder_m ? cv::norm(p - *shoulder_m) : 0.0;
  };
  float best = 0.f;
  for (std::size_t n = 0; n < search_offsets_m_.size(); ++n) {
    const cv::Vec3d p = start_m + search_offsets_m_[n];
    search_likelihood_[n] = eligible(p) ? likelihood_at(p, mask_integrals) : 0.f;
    best = std::max(best, search_likelihood_[n]);
  }
  // A bare forearm is a ridge of points that fit the cube as well as the hand, or better when the
  // hand holds something, and the best fit drifts along it towards the elbow. The hand is the end
  // of the ridge away from the shoulder: only points within distal_window_m of the most distal
  // good fit are eligible.
  double distal_m = 0.0;
  if (shoulder_m) {
    const float good = static_cast<float>(config_.distal_fraction) * best;
    for (std::size_t n = 0; n < search_offsets_m_.size(); ++n) {
      const cv::Vec3d p = start_m + search_offsets_m_[n];
      if (search_likelihood_[n] <= 0.f || search_likelihood_[n] < good || nearer_other_hand(p)) {
        continue;
      }
      distal_m = std::max(distal_m, from_shoulder_m(p));
    }
  }
  auto in_distal_window = [&](const cv::Vec3d& p) {
    return !shoulder_m ||
           (from_shoulder_m(p) >= distal_m - config_.distal_window_m && !nearer_other_hand(p));
  };
  float chosen = 0.f;
  for (std::size_t n = 0; n < search_offsets_m_.size(); ++n) {
    const float l = search_likelihood_[n];
    if (l > chosen && in_distal_window(start_m + search_offsets_m_[n])) chosen = l;
  }
  if (chosen <= 0.f) return {start_m, 0.f};
  // Along the hand the cube fits a plateau several lattice steps long (palm and fingers, or palm
  // and bare wrist) whose values differ only by noise: its best point jumps 4-5 cm between frames
  // of a still hand. The plateau's likelihood-weighted centre does not.
  const float coarse_plateau = static_cast<float>(config_.plateau_fraction) * chosen;
  cv::Vec3d coarse_sum{};
  double coarse_mass = 0.0;
  for (std::size_t n = 0; n < search_offsets_m_.size(); ++n) {
    const float l = search_likelihood_[n];
    const cv::Vec3d p = start_m + search_offsets_m_[n];
    if (l < coarse_plateau || !in_distal_window(p)) continue;
    coarse_sum += static_cast<double>(l) * p;
    coarse_mass += l;
  }
  const cv::Vec3d centre_m = coarse_sum / coarse_mass;
  RefinedHand out{start_m, 0.f};
  for (std::size_t n = 0; n < fine_offsets_m_.size(); ++n) {
    const cv::Vec3d p = centre_m + fine_offsets_m_[n];
    fine_likelihood_[n] = eligible(p) ? likelihood_at(p, mask_integrals) : 0.f;
    out.likelihood = std::max(out.likelihood, fine_likelihood_[n]);
  }
  const float plateau = static_cast<float>(config_.plateau_fraction) * out.likelihood;
  cv::Vec3d sum{};
  double mass = 0.0;
  for (std::size_t n = 0; n < fine_offsets_m_.size(); ++n) {
    if (fine_likelihood_[n] < plateau || fine_likelihood_[n] <= 0.f) continue;
    sum += static_cast<double>(fine_likelihood_[n]) * (centre_m + fine_offsets_m_[n]);
    mass += fine_likelihood_[n];
  }
  out.position_m = sum / mass;
  if (!shoulder_m || config_.distal_edge_weight <= 0.0) return out;
  cv::Vec3d along = out.position_m - *shoulder_m;
  along[2] = 0.0;
  const double along_length_m = cv::norm(along);
  if (along_length_m <= 0.0) return out;
  along /= along_length_m;
  const auto edge_m = distal_edge_m(
      out.position_m, along, static_cast<float>(config_.distal_edge_fraction) * out.likelihood,
      mask_integrals);
  if (edge_m) {
    out.position_m +=
        config_.distal_edge_weight * (*edge_m - config_.distal_edge_to_palm_m) * along;
  }
  return out;
}

std::optional<double> SubCellRefinement::distal_edge_m(
    const cv::Vec3d& from_m, const cv::Vec3d& along, float level,
    const std::vector<cv::Mat>& mask_integrals) const {
  double previous_m = 0.0;
  float previous_fit = likelihood_at(from_m, mask_integrals);
  const int steps =
      static_cast<int>(std::floor(config_.distal_edge_reach_m / config_.distal_edge_step_m));
  for (int k = 1; k <= steps; ++k) {
    const double at_m = k * config_.distal_edge_step_m;
    const cv::Vec3d p = from_m + at_m * along;
    if (!reachable_.contains(p)) return std::nullopt;
    const float fit = likelihood_at(p, mask_integrals);
    if (fit < level) {
      const double t = previous_fit > fit ? (previous_fit - level) / (previous_fit - fit) : 0.0;
      return previous_m + std::clamp(t, 0.0, 1.0) * (at_m - previous_m);
    }
    previous_m = at_m;
    previous_fit = fit;
  }
  return std::nullopt;
}

}  // namespace handgrid::tracker
