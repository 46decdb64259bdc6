// Which detected views are worth calibrating on: sharp enough, and not a repeat of one already
// taken (a board held still for several frames adds no information but weighs the fit).
#pragma once

#include "algorithms/calibration/corner_detection.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::calibration {

struct ViewSelectionLimits {
  // Edges wider than this are blurred (defocus or motion): their corners wander along the edge.
  // OpenCV's sharp sample photographs measure 2.5-3.5 px, the same blurred by sigma 1.5 px 5 px.
  double max_edge_width_px = 5.0;
  double min_contrast_grey = 40.0;  // too dark or washed out to locate edges reliably
  // A view whose corners lie, on average, closer than this share of the image diagonal to those
  // of an accepted view repeats it.
  double duplicate_fraction_of_diagonal = 0.01;
  // A partial ChArUco view with fewer corners pins the lens down too little to be worth a view.
  int min_partial_corners = 8;
};

enum class ViewRejection {
  none,
  no_board,
  blurred,
  low_contrast,
  duplicate,
  too_few_corners,
  collinear_corners
};

const char* view_rejection_text(ViewRejection rejection);

// Mean distance, pixels, between corresponding corners of two detections of the same board.
double mean_corner_distance_px(const std::vector<cv::Point2f>& a,
                               const std::vector<cv::Point2f>& b);

// How far apart two views of the same board are: the mean distance over the corners they share
// (a chessboard read from either end), or infinity when they share under half of b's corners.
double view_distance_px(const BoardView& a, const BoardView& b);

// The first reason to drop `candidate`, given the views accepted so far; `duplicate_of` receives
// the index of the accepted view it repeats. Views with ids are compared on the corners they
// share; a view sharing most of its corners with an accepted one and lying close to it repeats it.
ViewRejection judge_view(const BoardDetection& candidate, const std::vector<BoardView>& accepted,
                         const cv::Size& image_size, const ViewSelectionLimits& limits,
                         int* duplicate_of = nullptr);

}  // namespace handgrid::calibration
