// The board frame is tied to the world by the placement, so solvePnP's board -> camera pose
// composes directly into the world -> camera pose calibration.yaml stores.
#include "algorithms/calibration/extrinsics.hpp"

#include "algorithms/geometry/triangulation.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace handgrid::calibration {

namespace {

cv::Matx33d board_to_world_rotation(const DeskBoardPlacement& placement) {
  const double c = std::cos(placement.yaw_rad), s = std::sin(placement.yaw_rad);
  return {c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0};
}

}  // namespace

std::vector<cv::Vec3d> board_corners_world_m(const BoardSpec& board,
                                             const DeskBoardPlacement& placement) {
  const cv::Matx33d rotation = board_to_world_rotation(placement);
  std::vector<cv::Vec3d> world;
  for (const cv::Point3f& p : board_points_m(board)) {
    world.push_back(rotation * cv::Vec3d(p.x, p.y, p.z) + placement.first_corner_m);
  }
  return world;
}

CameraPose solve_camera_pose(const CameraCalibration& intrinsics, const BoardView& view,
                             const BoardSpec& board, const DeskBoardPlacement& placement) {
  const std::vector<cv::Point2f>& corners = view.corners;
  if (corners.size() < 4 ||
      (view.ids.empty() && static_cast<int>(corners.size()) != board.corner_count())) {
    throw std::invalid_argument("solve_camera_pose: too few corners, or not the board's");
  }
  const std::vector<cv::Point3f> object = view_points_m(board, view);
  cv::Vec3d rvec, tvec;
  cv::solvePnP(object, corners, cv::Mat(intrinsics.K), cv::Mat(intrinsics.D), rvec, tvec, false,
               cv::SOLVEPNP_IPPE);
  cv::solvePnPRefineLM(object, corners, cv::Mat(intrinsics.K), cv::Mat(intrinsics.D), rvec, tvec);
  cv::Matx33d board_to_camera;
  cv::Rodrigues(rvec, board_to_camera);

  // X_c = R_cb X_b + t_cb and X_b = R_wb^T (X_w - o) give R = R_cb R_wb^T, t = t_cb - R o.
  CameraPose pose;
  pose.R = board_to_camera * board_to_world_rotation(placement).t();
  pose.t = tvec - pose.R * placement.first_corner_m;
  pose.centre_m = -(pose.R.t() * pose.t);

  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, cv::Mat(intrinsics.K), cv::Mat(intrinsics.D), projected);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2f d = projected[i] - corners[i];
    sum_sq += d.dot(d);
  }
  pose.rms_px = std::sqrt(sum_sq / static_cast<double>(corners.size()));
  return pose;
}

BoardAgreement board_agreement(const std::vector<CameraCalibration>& cameras,
                               const std::vector<BoardView>& view_per_camera,
                               const std::vector<cv::Vec3d>& world_corners_m) {
  if (cameras.size() != view_per_camera.size()) {
    throw std::invalid_argument("board_agreement: need one view per camera");
  }
  // pixels_by_id[corner][camera]; a corner counts when every camera sees it.
  std::map<int, std::vector<cv::Point2d>> pixels_by_id;
  for (const BoardView& view : view_per_camera) {
    for (std::size_t i = 0; i < view.corners.size(); ++i) {
      const int id = view.id_of(i);
      if (id < 0 || id >= static_cast<int>(world_corners_m.size())) {
        throw std::invalid_argument("board_agreement: a camera's corners do not match the board");
      }
      pixels_by_id[id].emplace_back(view.corners[i].x, view.corners[i].y);
    }
  }
  BoardAgreement agreement;
  double sum_m = 0.0;
  for (const auto& [corner, pixels] : pixels_by_id) {
    if (pixels.size() != cameras.size()) continue;
    const std::optional<cv::Vec3d> point = triangulate_point(cameras, pixels);
    if (!point) continue;
    const double error_m = cv::norm(*point - world_corners_m[static_cast<std::size_t>(corner)]);
    sum_m += error_m;
    agreement.max_error_m = std::max(agreement.max_error_m, error_m);
    ++agreement.corners;
  }
  if (agreement.corners > 0) agreement.mean_error_m = sum_m / agreement.corners;
  return agreement;
}

ExtrinsicVerdict judge_extrinsics(const std::vector<CameraPose>& poses,
                                  const BoardAgreement& agreement, const ExtrinsicLimits& limits) {
  ExtrinsicVerdict verdict;
  std::ostringstream text;
  text.precision(2);
  text << std::fixed;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].rms_px > limits.max_rms_px) {
      text.str("");
      text << "cam" << i << " reprojects the board with " << poses[i].rms_px
           << " px error (good is under " << limits.max_rms_px
           << " px): redo its intrinsics or check the board lies flat";
      verdict.reasons.push_back(text.str());
    }
    if (poses[i].centre_m[2] <= 0.0) {
      verdict.reasons.push_back("cam" + std::to_string(i) +
                                " comes out below the desk: the board's first corner or yaw is "
                                "not where it was placed");
    }
  }
  if (agreement.corners == 0) {
    verdict.reasons.push_back("the cameras' views of the board could not be triangulated");
  } else if (agreement.mean_error_m > limits.max_mean_agreement_m) {
    text.str("");
    text << "the cameras disagree on the board's corners by " << agreement.mean_error_m * 1000.0
         << " mm on average (good is under " << limits.max_mean_agreement_m * 1000.0
         << " mm): the board moved between the two images, or an intrinsic calibration is off";
    verdict.reasons.push_back(text.str());
  }
  verdict.good = verdict.reasons.empty();
  return verdict;
}

}  // namespace handgrid::calibration
