// Intrinsic fit through cv::calibrateCamera's extended form, which also returns the per-view
// errors and the parameter standard deviations the verdict uses.
#include "algorithms/calibration/intrinsics.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <stdexcept>

namespace handgrid::calibration {

IntrinsicFit fit_intrinsics(const std::vector<BoardView>& views, const BoardSpec& board,
                            const cv::Size& image_size, const IntrinsicFitOptions& options) {
  if (views.size() < 3) {
    throw std::invalid_argument("fit_intrinsics: at least three views of the board are needed");
  }
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const BoardView& view : views) {
    object.push_back(view_points_m(board, view));
    image.push_back(view.corners);
  }
  cv::Mat K, D, std_intrinsics, std_extrinsics, per_view;
  std::vector<cv::Mat> rvecs, tvecs;
  const int flags = options.fit_k3 ? 0 : cv::CALIB_FIX_K3;
  IntrinsicFit fit;
  fit.rms_px = cv::calibrateCamera(
      object, image, image_size, K, D, rvecs, tvecs, std_intrinsics, std_extrinsics, per_view,
      flags, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-10));
  fit.K = cv::Matx33d(K);
  for (int i = 0; i < 5; ++i) fit.D[i] = D.at<double>(i);
  for (int i = 0; i < per_view.rows; ++i) fit.view_rms_px.push_back(per_view.at<double>(i));
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    fit.board_rvec.emplace_back(rvecs[i].at<double>(0), rvecs[i].at<double>(1),
                                rvecs[i].at<double>(2));
    fit.board_tvec_m.emplace_back(tvecs[i].at<double>(0), tvecs[i].at<double>(1),
                                  tvecs[i].at<double>(2));
  }
  for (int i = 0; i < 4; ++i) fit.intrinsic_std_px[i] = std_intrinsics.at<double>(i);
  return fit;
}

double board_tilt_rad(const cv::Vec3d& board_rvec) {
  cv::Matx33d rotation;
  cv::Rodrigues(board_rvec, rotation);
  // The board's normal in camera coordinates is the third column of board -> camera.
  return std::acos(std::min(1.0, std::abs(rotation(2, 2))));
}

}  // namespace handgrid::calibration
