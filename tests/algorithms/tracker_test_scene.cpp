// Synthetic rig and cube rendering for the tracker tests.
#include "tests/algorithms/tracker_test_scene.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace handgrid::tracker::test {

CameraCalibration look_at_camera(const cv::Vec3d& centre_m, const cv::Vec3d& target_m,
                                 double focal_px, cv::Size image_px) {
  const cv::Vec3d forward = cv::normalize(target_m - centre_m);
  const cv::Vec3d right = cv::normalize(forward.cross(cv::Vec3d(0, 0, 1)));
  const cv::Vec3d down = forward.cross(right);
  CameraCalibration camera;
  camera.K = cv::Matx33d(focal_px, 0, (image_px.width - 1) / 2.0, 0, focal_px,
                         (image_px.height - 1) / 2.0, 0, 0, 1);
  camera.R = cv::Matx33d(right[0], right[1], right[2], down[0], down[1], down[2], forward[0],
                         forward[1], forward[2]);
  camera.t = -(camera.R * centre_m);
  return camera;
}

RigCalibration front_and_side_rig() {
  RigCalibration rig;
  const cv::Size image(640, 480);
  rig.cameras.push_back(look_at_camera({0.85, 1.5, 0.6}, {0.85, 0.15, 0.1}, 500.0, image));
  rig.cameras.push_back(look_at_camera({2.0, 0.15, 0.6}, {0.85, 0.15, 0.1}, 500.0, image));
  return rig;
}

cv::Mat render_cubes(const CameraCalibration& camera, cv::Size image_px,
                     const std::vector<cv::Vec3d>& cubes_m, double cube_m) {
  cv::Mat image(image_px, CV_8UC3, cv::Scalar(95, 95, 95));
  cv::rectangle(image, cv::Rect(0, 0, image_px.width, image_px.height / 4),
                cv::Scalar(180, 210, 225), cv::FILLED);  // beige wall, RGB (225, 210, 180)
  std::vector<cv::Vec3d> far_to_near = cubes_m;
  std::sort(far_to_near.begin(), far_to_near.end(), [&](const cv::Vec3d& a, const cv::Vec3d& b) {
    return to_camera(camera, a)[2] > to_camera(camera, b)[2];
  });
  for (const cv::Vec3d& centre : far_to_near) {
    std::vector<cv::Point> corners;
    for (int corner = 0; corner < 8; ++corner) {
      const cv::Vec3d offset((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                             (corner & 4) ? 0.5 : -0.5);
      const cv::Point2d px = project(camera, centre + cube_m * offset);
      corners.emplace_back(cvRound(px.x), cvRound(px.y));
    }
    std::vector<cv::Point> hull;
    cv::convexHull(corners, hull);
    cv::fillConvexPoly(image, hull, cv::Scalar(kSkinBgr[0], kSkinBgr[1], kSkinBgr[2]));
  }
  return image;
}

std::vector<cv::Mat> render_rig_cubes(const RigCalibration& rig,
                                      const std::vector<cv::Vec3d>& hands_m) {
  std::vector<cv::Mat> images;
  for (const CameraCalibration& camera : rig.cameras) {
    images.push_back(render_cubes(camera, {rig.image_width, rig.image_height}, hands_m, 0.05));
  }
  return images;
}

}  // namespace handgrid::tracker::test
