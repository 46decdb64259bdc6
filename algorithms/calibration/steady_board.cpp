// Motion is measured between consecutive frames, not against the run's first frame, so a slow
// drift of under max_motion_px per frame counts as still: at 30 fps that is under a pixel of
// smear within any one exposure.
#include "algorithms/calibration/steady_board.hpp"

#include "algorithms/calibration/view_selection.hpp"

namespace handgrid::calibration {

bool SteadyBoard::update(const BoardDetection& detection) {
  if (!detection.found) {
    still_frames_ = 0;
    previous_ = {};
    return false;
  }
  const BoardView view = detection.view();
  const bool still =
      !previous_.corners.empty() && view_distance_px(previous_, view) <= limits_.max_motion_px;
  still_frames_ = still ? still_frames_ + 1 : 1;
  previous_ = view;
  if (still_frames_ < limits_.frames) return false;
  still_frames_ = 0;
  previous_ = {};
  return true;
}

}  // namespace handgrid::calibration
