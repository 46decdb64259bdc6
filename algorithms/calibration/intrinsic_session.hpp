// One camera's intrinsic calibration as a sequence of steps a caller drives: offer images one by
// one (files, a live camera, the serial console's capture loop), then fit and judge. Progress
// is reported through a callback so any front end can show it.
#pragma once

#include "algorithms/calibration/coverage.hpp"
#include "algorithms/calibration/intrinsic_verdict.hpp"
#include "algorithms/calibration/intrinsics.hpp"
#include "algorithms/calibration/view_selection.hpp"

#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace handgrid::calibration {

struct ViewOutcome {
  std::string name;  // what the caller called the image (file name, frame number)
  ViewRejection rejection = ViewRejection::none;
  int duplicate_of = -1;  // index of the accepted view it repeats
  double edge_width_px = 0.0;
};

struct IntrinsicProgress {
  int offered = 0;   // images offered so far
  int accepted = 0;  // of them, views kept for the fit
  const ViewOutcome* last = nullptr;
  bool fitting = false;  // set once, just before the (slow) fit starts
};

struct IntrinsicReport {
  std::optional<IntrinsicFit> fit;      // empty with fewer than three accepted views
  std::vector<std::string> view_names;  // accepted views, in fit order
  CoverageMap coverage;
  IntrinsicVerdict verdict;
};

struct IntrinsicSessionOptions {
  ViewSelectionLimits selection;
  IntrinsicFitOptions fit;
  IntrinsicVerdictLimits verdict;
};

class IntrinsicSession {
 public:
  using ProgressCallback = std::function<void(const IntrinsicProgress&)>;

  IntrinsicSession(const BoardSpec& board, const cv::Size& image_size,
                   IntrinsicSessionOptions options = {}, ProgressCallback progress = {});

  // image: CV_8UC1 or CV_8UC3 BGR of the session's size; throws std::invalid_argument otherwise.
  ViewOutcome offer(const cv::Mat& image, const std::string& name);
  // The same for a board the caller has detected already (a live capture that detects every
  // frame to see whether the board is held still).
  ViewOutcome offer_detection(const BoardDetection& detection, const std::string& name);

  int accepted_views() const { return static_cast<int>(views_.size()); }
  const CoverageMap& coverage() const { return coverage_; }
  const BoardSpec& board() const { return board_; }
  const cv::Size& image_size() const { return image_size_; }
  const IntrinsicSessionOptions& options() const { return options_; }

  // Fits on the views accepted so far and judges the result; offering more afterwards and
  // finishing again is allowed.
  IntrinsicReport finish() const;

 private:
  BoardSpec board_;
  cv::Size image_size_;
  IntrinsicSessionOptions options_;
  ProgressCallback progress_;
  std::vector<BoardView> views_;
  std::vector<std::string> names_;
  CoverageMap coverage_;
  int offered_ = 0;
};

}  // namespace handgrid::calibration
