// The session keeps only corners, not images, so a long capture costs a few kilobytes per view.
#include "algorithms/calibration/intrinsic_session.hpp"

#include "algorithms/calibration/corner_detection.hpp"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace handgrid::calibration {

IntrinsicSession::IntrinsicSession(const BoardSpec& board, const cv::Size& image_size,
                                   IntrinsicSessionOptions options, ProgressCallback progress)
    : board_(board),
      image_size_(image_size),
      options_(options),
      progress_(std::move(progress)),
      coverage_(image_size) {}

ViewOutcome IntrinsicSession::offer(const cv::Mat& image, const std::string& name) {
  if (image.size() != image_size_ || (image.type() != CV_8UC1 && image.type() != CV_8UC3)) {
    throw std::invalid_argument("IntrinsicSession::offer: " + name + " is " +
                                std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                                ", the session expects " + std::to_string(image_size_.width) + "x" +
                                std::to_string(image_size_.height) + " 8-bit images");
  }
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  return offer_detection(detect_board(gray, board_), name);
}

ViewOutcome IntrinsicSession::offer_detection(const BoardDetection& detection,
                                              const std::string& name) {
  ViewOutcome outcome;
  outcome.name = name;
  outcome.edge_width_px = detection.edge_width_px;
  outcome.rejection =
      judge_view(detection, views_, image_size_, options_.selection, &outcome.duplicate_of);
  if (outcome.rejection == ViewRejection::none) {
    views_.push_back(detection.view());
    names_.push_back(name);
    coverage_.add_view(detection.corners);
  }
  ++offered_;
  if (progress_) {
    IntrinsicProgress progress;
    progress.offered = offered_;
    progress.accepted = accepted_views();
    progress.last = &outcome;
    progress_(progress);
  }
  return outcome;
}

IntrinsicReport IntrinsicSession::finish() const {
  IntrinsicReport report{std::nullopt, names_, coverage_, {}};
  if (views_.size() >= 3) {
    if (progress_) {
      IntrinsicProgress progress;
      progress.offered = offered_;
      progress.accepted = accepted_views();
      progress.fitting = true;
      progress_(progress);
    }
    report.fit = fit_intrinsics(views_, board_, image_size_, options_.fit);
  }
  report.verdict = judge_intrinsics(report.fit ? &*report.fit : nullptr, accepted_views(),
                                    coverage_, options_.verdict);
  return report;
}

}  // namespace handgrid::calibration
