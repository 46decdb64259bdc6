// What both desk-board tests (chessboard and ChArUco) require of a solved camera pose and of the
// two cameras' agreement on the board, so the two boards are held to the same bar.
#pragma once

#include "algorithms/calibration/extrinsics.hpp"
#include "algorithms/geometry/camera_model.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <vector>

namespace handgrid::calibration::test {

inline double rotation_difference_rad(const cv::Matx33d& a, const cv::Matx33d& b) {
  cv::Vec3d rvec;
  cv::Rodrigues(a * b.t(), rvec);
  return cv::norm(rvec);
}

// Within 1 px reprojection, 5 mm of the true camera centre and 0.3 degrees of its rotation.
inline void expect_pose_near_truth(const CameraPose& pose, const CameraCalibration& truth,
                                   int camera) {
  EXPECT_LT(pose.rms_px, 1.0) << "cam" << camera;
  EXPECT_LT(cv::norm(pose.centre_m - camera_centre_m(truth)), 0.005) << "cam" << camera;
  EXPECT_LT(rotation_difference_rad(pose.R, truth.R), 0.3 * CV_PI / 180.0) << "cam" << camera;
}

// The cameras of `rig` moved to their solved poses, then compared on the board's corners.
inline BoardAgreement agreement_of_solved(const std::vector<CameraCalibration>& rig_cameras,
                                          const std::vector<CameraPose>& poses,
                                          const std::vector<BoardView>& views,
                                          const BoardSpec& board,
                                          const DeskBoardPlacement& placement) {
  std::vector<CameraCalibration> solved = rig_cameras;
  for (std::size_t camera = 0; camera < poses.size(); ++camera) {
    solved[camera].R = poses[camera].R;
    solved[camera].t = poses[camera].t;
  }
  return board_agreement(solved, views, board_corners_world_m(board, placement));
}

}  // namespace handgrid::calibration::test
