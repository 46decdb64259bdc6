// Supersampling works through the camera model itself: K scaled about pixel centres with the
// same distortion describes the finer sensor exactly, and an area average brings it back.
#include "simulator/render/calibration_views.hpp"

#include "simulator/render/camera_rays.hpp"
#include "simulator/render/lighting.hpp"
#include "simulator/render/renderer.hpp"
#include "simulator/render/sensor_model.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

namespace handgrid::sim {

namespace {

WorkerFrame worker_away() {
  WorkerFrame frame;
  frame.left.present = false;
  frame.right.present = false;
  return frame;
}

CameraCalibration supersampled(const CameraCalibration& camera, int factor) {
  CameraCalibration fine = camera;
  const double f = factor, shift = 0.5 * (factor - 1);
  fine.K = cv::Matx33d(camera.K(0, 0) * f, camera.K(0, 1) * f, camera.K(0, 2) * f + shift, 0.0,
                       camera.K(1, 1) * f, camera.K(1, 2) * f + shift, 0.0, 0.0, 1.0);
  return fine;
}

// Rotation by angle about a unit axis (Rodrigues).
cv::Matx33d rotation_about(const cv::Vec3d& axis, double angle_rad) {
  cv::Matx33d rotation;
  cv::Rodrigues(cv::Vec3d(cv::normalize(axis) * angle_rad), rotation);
  return rotation;
}

}  // namespace

CalibrationViewRenderer::CalibrationViewRenderer(const RigCalibration& rig,
                                                 const WorkbenchLayout& layout,
                                                 const RenderOptions& options, int supersample)
    : rig_(rig), options_(options), scene_(layout, options), supersample_(supersample) {
  if (supersample < 1) throw std::invalid_argument("CalibrationViewRenderer: supersample < 1");
  for (const CameraCalibration& camera : rig_.cameras) {
    rays_.push_back(make_camera_rays(supersampled(camera, supersample_),
                                     rig_.image_width * supersample_,
                                     rig_.image_height * supersample_));
  }
}

cv::Mat CalibrationViewRenderer::render(int camera_index, const ChessboardTarget& target,
                                        const BoardPose& pose, std::int64_t frame_index) const {
  SceneGeometry scene = scene_.build(worker_away());
  add_chessboard(target, pose, scene);
  const cv::Size image_size(rig_.image_width, rig_.image_height);
  // Frames a tenth of a second apart, as an integrator moving the board would take them.
  const Lighting light = lighting_at(frame_index * 100000, options_);
  cv::Mat radiance = render_radiance(rays_.at(static_cast<std::size_t>(camera_index)), scene, light,
                                     options_.contact_shadows);
  if (supersample_ > 1) {
    cv::Mat averaged;
    cv::resize(radiance, averaged, image_size, 0.0, 0.0, cv::INTER_AREA);
    radiance = averaged;
  }
  return expose_image(radiance, options_, frame_index, camera_index);
}

std::vector<BoardPose> air_board_poses(const CameraCalibration& camera, const cv::Size& image_size,
                                       const ChessboardTarget& target,
                                       const AirPoseOptions& options) {
  std::mt19937_64 random(options.seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random() >> 11) * 0x1.0p-53;
  };
  const cv::Matx33d camera_to_world = camera.R.t();
  const cv::Vec3d centre_m = camera_centre_m(camera);
  const cv::Vec2d board_half(0.5 * (target.inner_cols - 1) * target.square_m,
                             0.5 * (target.inner_rows - 1) * target.square_m);
  auto pose_fits = [&](const BoardPose& pose) {
    for (const cv::Vec3d& corner : chessboard_corners_world_m(target, pose)) {
      const cv::Vec3d c = to_camera(camera, corner);
      const cv::Point2d p = project(camera, corner);
      if (c[2] <= 0.05 || p.x < options.margin_px || p.y < options.margin_px ||
          p.x > image_size.width - 1 - options.margin_px ||
          p.y > image_size.height - 1 - options.margin_px) {
        return false;
      }
    }
    return true;
  };
  std::vector<BoardPose> poses;
  for (int attempt = 0; static_cast<int>(poses.size()) < options.count; ++attempt) {
    if (attempt > 50 * options.count) {
      throw std::runtime_error("air_board_poses: the board does not fit this camera's view");
    }
    // Aim at the cells of a 3x3 grid in turn.
    const int cell = static_cast<int>(poses.size()) % 9;
    const cv::Point2d aim((cell % 3 + uniform(0.2, 0.8)) / 3.0 * image_size.width,
                          (cell / 3 + uniform(0.2, 0.8)) / 3.0 * image_size.height);
    const cv::Point2d image_centre(camera.K(0, 2), camera.K(1, 2));
    const double depth_m = uniform(options.near_m, options.far_m);
    const double tilt_dir = uniform(0.0, 2.0 * CV_PI);
    const double tilt = uniform(0.55, 1.0) * options.max_tilt_rad;
    const double roll = uniform(-0.4, 0.4);
    // Board axes in camera coordinates: facing the camera (x along image x, z toward the
    // camera, so y up the image), then rolled and tilted.
    const cv::Matx33d board_in_camera =
        rotation_about({std::cos(tilt_dir), std::sin(tilt_dir), 0.0}, tilt) *
        rotation_about({0.0, 0.0, 1.0}, roll) *
        cv::Matx33d(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
    // Slide the board from the aimed point toward the image centre until all of it is in view,
    // so views aimed at the border reach it.
    for (double toward_aim = 1.0; toward_aim >= 0.0; toward_aim -= 0.1) {
      const cv::Point2d target_px = image_centre + (aim - image_centre) * toward_aim;
      const cv::Vec3d ray_camera((target_px.x - camera.K(0, 2)) / camera.K(0, 0),
                                 (target_px.y - camera.K(1, 2)) / camera.K(1, 1), 1.0);
      BoardPose pose;
      pose.board_to_world = camera_to_world * board_in_camera;
      pose.first_corner_m =
          camera_to_world * (ray_camera * depth_m -
                             board_in_camera * cv::Vec3d(board_half[0], board_half[1], 0.0)) +
          centre_m;
      if (pose_fits(pose)) {
        poses.push_back(pose);
        break;
      }
    }
  }
  return poses;
}

BoardPose desk_board_pose(const WorkbenchLayout& layout, const ChessboardTarget& target) {
  // On the tower base board (12 mm high), centred on it.
  constexpr double kTowerBoardTopM = 0.012;
  BoardPose pose;
  pose.first_corner_m = {layout.tower_base_m[0] - 0.5 * (target.inner_cols - 1) * target.square_m,
                         layout.tower_base_m[1] - 0.5 * (target.inner_rows - 1) * target.square_m,
                         kTowerBoardTopM + target.thickness_m};
  return pose;
}

}  // namespace handgrid::sim
