// Verdicts, coverage and view selection on corners projected from hand-placed boards, and blur
// and duplicate rejection on OpenCV's sample photographs.
#include "algorithms/calibration/coverage.hpp"
#include "algorithms/calibration/intrinsic_session.hpp"
#include "algorithms/calibration/intrinsic_verdict.hpp"
#include "algorithms/calibration/view_selection.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace handgrid::calibration {
namespace {

const BoardSpec kBoard{9, 6, 0.025};
const cv::Size kImage(640, 480);
const cv::Matx33d kK(500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0);

// The board's centre at pixel (u, v), distance_m away, tilted by tilt_rad about the image x axis.
std::vector<cv::Point2f> board_view(double u, double v, double distance_m, double tilt_rad) {
  const cv::Vec3d rvec(tilt_rad, 0.0, 0.0);
  cv::Matx33d rotation;
  cv::Rodrigues(rvec, rotation);
  const cv::Vec3d half(4 * kBoard.square_m, 2.5 * kBoard.square_m, 0.0);
  const cv::Vec3d centre((u - kK(0, 2)) / kK(0, 0) * distance_m,
                         (v - kK(1, 2)) / kK(1, 1) * distance_m, distance_m);
  const cv::Vec3d tvec = centre - rotation * half;
  std::vector<cv::Point2f> pixels;
  cv::projectPoints(board_points_m(kBoard), rvec, tvec, kK, cv::noArray(), pixels);
  return pixels;
}

// Thirteen views: a 3x3 grid of positions at 0.5 m, so each board reaches into the neighbouring
// regions, alternately tilted by 30 and -11 degrees, and one more in each corner region.
std::vector<std::vector<cv::Point2f>> covering_views() {
  std::vector<std::vector<cv::Point2f>> views;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const double tilt = (row + col) % 2 == 0 ? 0.52 : -0.2;
      views.push_back(board_view(110 + 210 * col, 90 + 150 * row, 0.5, tilt));
    }
  }
  for (const double u : {140.0, 500.0}) {
    for (const double v : {110.0, 370.0}) views.push_back(board_view(u, v, 0.6, -0.45));
  }
  return views;
}

std::vector<BoardView> as_views(const std::vector<std::vector<cv::Point2f>>& corners) {
  std::vector<BoardView> views;
  for (const auto& view : corners) views.push_back({view, {}});
  return views;
}

CoverageMap coverage_of(const std::vector<std::vector<cv::Point2f>>& views) {
  CoverageMap coverage(kImage);
  for (const auto& view : views) coverage.add_view(view);
  return coverage;
}

TEST(CalibrationCoverage, CountsEachViewOncePerCell) {
  CoverageMap coverage(kImage, 4, 2);
  // Two corners in cell (0, 0), one in (3, 1), one outside the image.
  coverage.add_view({{10, 10}, {20, 30}, {630, 470}, {700, 10}});
  coverage.add_view({{15, 15}});
  EXPECT_EQ(coverage.views_in_cell(0, 0), 2);
  EXPECT_EQ(coverage.views_in_cell(3, 1), 1);
  EXPECT_EQ(coverage.views_in_cell(1, 0), 0);
  EXPECT_DOUBLE_EQ(coverage.covered_cell_share(), 2.0 / 8.0);
  EXPECT_EQ(coverage.views_in_region(0), 2);  // top left
  EXPECT_EQ(coverage.views_in_region(8), 1);  // bottom right
  EXPECT_EQ(coverage.text_rows()[0], "2...");
  EXPECT_EQ(coverage.text_rows()[1], "...1");
}

TEST(CalibrationVerdict, WellSpreadTiltedViewsAreGood) {
  const auto views = covering_views();
  const IntrinsicFit fit = fit_intrinsics(as_views(views), kBoard, kImage);
  EXPECT_NEAR(fit.K(0, 0), 500.0, 0.5);
  const IntrinsicVerdict verdict = judge_intrinsics(&fit, 13, coverage_of(views));
  EXPECT_EQ(verdict.kind, IntrinsicVerdictKind::good);
  EXPECT_TRUE(verdict.reasons.empty()) << verdict.reasons.front();
}

TEST(CalibrationVerdict, TooFewViewsAskForMore) {
  const auto all = covering_views();
  const std::vector<std::vector<cv::Point2f>> views(all.begin(), all.begin() + 5);
  const IntrinsicFit fit = fit_intrinsics(as_views(views), kBoard, kImage);
  const IntrinsicVerdict verdict = judge_intrinsics(&fit, 5, coverage_of(views));
  EXPECT_EQ(verdict.kind, IntrinsicVerdictKind::collect_more_views);
  ASSERT_FALSE(verdict.reasons.empty());
  EXPECT_NE(verdict.reasons[0].find("only 5 usable views"), std::string::npos);
}

TEST(CalibrationVerdict, NamesTheRegionsNeverCovered) {
  // Every view in the top half: the bottom row of regions stays empty.
  std::vector<std::vector<cv::Point2f>> views;
  for (int i = 0; i < 12; ++i) {
    views.push_back(board_view(110 + 40 * i, 150, 1.0, i % 2 == 0 ? 0.5 : -0.5));
  }
  const IntrinsicFit fit = fit_intrinsics(as_views(views), kBoard, kImage);
  const IntrinsicVerdict verdict = judge_intrinsics(&fit, 12, coverage_of(views));
  EXPECT_EQ(verdict.kind, IntrinsicVerdictKind::collect_more_views);
  EXPECT_EQ(verdict.missing_regions,
            (std::vector<std::string>{"bottom left", "bottom", "bottom right"}));
}

TEST(CalibrationVerdict, FrontalViewsOnlyAskForTilt) {
  std::vector<std::vector<cv::Point2f>> views;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      views.push_back(board_view(110 + 140 * col, 90 + 150 * row, 0.8 + 0.05 * col, 0.05));
    }
  }
  const IntrinsicFit fit = fit_intrinsics(as_views(views), kBoard, kImage);
  const IntrinsicVerdict verdict = judge_intrinsics(&fit, 12, coverage_of(views));
  EXPECT_EQ(verdict.kind, IntrinsicVerdictKind::collect_more_views);
  ASSERT_EQ(verdict.reasons.size(), 1u);
  EXPECT_NE(verdict.reasons[0].find("tilt"), std::string::npos);
}

TEST(CalibrationVerdict, ABadViewMakesAPoorFitAndIsNamed) {
  auto views = covering_views();
  // View 4's corners displaced as a smeared, mis-detected board would be.
  for (std::size_t i = 0; i < views[4].size(); ++i) {
    views[4][i] += cv::Point2f(i % 2 == 0 ? 6.0f : -6.0f, i % 3 == 0 ? 5.0f : -4.0f);
  }
  const IntrinsicFit fit = fit_intrinsics(as_views(views), kBoard, kImage);
  const IntrinsicVerdict verdict = judge_intrinsics(&fit, 13, coverage_of(views));
  EXPECT_EQ(verdict.kind, IntrinsicVerdictKind::poor_fit);
  EXPECT_EQ(verdict.outlier_views, std::vector<int>{4});
}

TEST(CalibrationViewSelection, RepeatedBoardIsADuplicateEvenFromTheOtherEnd) {
  const auto view = board_view(320, 240, 0.8, 0.3);
  BoardDetection again{true, view, 2.0, 150.0, {}, false};
  // 1 % of the 800 px diagonal is 8 px: a 3 px shift repeats the view, a 20 px one does not.
  for (cv::Point2f& p : again.corners) p += cv::Point2f(3.0f, 0.0f);
  int duplicate_of = -1;
  EXPECT_EQ(judge_view(again, {BoardView{view, {}}}, kImage, {}, &duplicate_of),
            ViewRejection::duplicate);
  EXPECT_EQ(duplicate_of, 0);
  std::reverse(again.corners.begin(), again.corners.end());
  EXPECT_EQ(judge_view(again, {BoardView{view, {}}}, kImage, {}), ViewRejection::duplicate);
  for (cv::Point2f& p : again.corners) p += cv::Point2f(17.0f, 0.0f);
  EXPECT_EQ(judge_view(again, {BoardView{view, {}}}, kImage, {}), ViewRejection::none);
}

TEST(CalibrationViewSelection, RejectsBlurAndLowContrastByTheirLimits) {
  BoardDetection detection{true, board_view(320, 240, 0.8, 0.3), 5.5, 150.0, {}, false};
  EXPECT_EQ(judge_view(detection, {}, kImage, {}), ViewRejection::blurred);
  detection.edge_width_px = 2.0;
  detection.contrast_grey = 30.0;
  EXPECT_EQ(judge_view(detection, {}, kImage, {}), ViewRejection::low_contrast);
  detection.found = false;
  EXPECT_EQ(judge_view(detection, {}, kImage, {}), ViewRejection::no_board);
}

TEST(CalibrationViewSelection, BlurredAndRepeatedPhotographsAreSkipped) {
  const cv::Mat sharp =
      cv::imread("/usr/share/doc/opencv-doc/examples/data/left01.jpg", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(sharp.empty()) << "opencv-doc missing (scripts/packages/tracker.txt)";
  cv::Mat blurred;
  cv::GaussianBlur(sharp, blurred, cv::Size(0, 0), 2.5);
  IntrinsicSession session(kBoard, sharp.size());
  EXPECT_EQ(session.offer(sharp, "left01").rejection, ViewRejection::none);
  EXPECT_EQ(session.offer(sharp, "left01 again").rejection, ViewRejection::duplicate);
  const ViewOutcome soft = session.offer(blurred, "left01 blurred");
  EXPECT_EQ(soft.rejection, ViewRejection::blurred) << "edge width " << soft.edge_width_px;
  EXPECT_EQ(session.accepted_views(), 1);
}

}  // namespace
}  // namespace handgrid::calibration
