#include "algorithms/calibration/board_movement.hpp"

#include "algorithms/calibration/corner_detection.hpp"

#include <vector>

namespace handgrid::calibration {

std::optional<MovementCheck> check_board_movement(const CameraCalibration& camera,
                                                  const cv::Mat& gray, const BoardSpec& board,
                                                  const DeskBoardPlacement& placement) {
  const BoardDetection detection = detect_board(gray, board);
  if (!detection.found || detection.corners.size() < 4) return std::nullopt;
  const std::optional<BoardView> view = canonical_view(gray, detection.view(), board);
  if (!view) return std::nullopt;
  const std::vector<cv::Vec3d> world = board_corners_world_m(board, placement);
  std::vector<cv::Vec3d> seen_world;
  seen_world.reserve(view->corners.size());
  for (std::size_t i = 0; i < view->corners.size(); ++i) {
    seen_world.push_back(world[static_cast<std::size_t>(view->id_of(i))]);
  }
  return check_movement(camera, seen_world, view->corners);
}

}  // namespace handgrid::calibration
