// Marker corners are not refined on their own: the ChArUco corners between the markers are the
// ones calibrated on. interpolateCornersCharuco refines those with a fixed window that reaches
// the markers' borders on a small board, which pulls the corners toward them; they are refined
// again on the image with the markers painted over.
#include "algorithms/calibration/charuco_detection.hpp"

#include "algorithms/calibration/edge_profile.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <utility>

namespace handgrid::calibration {

namespace {

const std::array<std::pair<const char*, int>, 21> kDictionaries{{
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
}};

std::string upper(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

// The image with every detected marker painted over in the paper's grey, out into the white
// margin around it: around the inner corners only the chessboard is left, so the corners can be
// refined with a window as wide as a chessboard's.
cv::Mat without_markers(const cv::Mat& gray,
                        const std::vector<std::vector<cv::Point2f>>& marker_corners,
                        const BoardSpec& board) {
  cv::Mat painted = gray.clone();
  const double grow = 0.5 * (1.0 + board.square_m / board.marker_m);  // halfway to the square
  for (const std::vector<cv::Point2f>& marker : marker_corners) {
    const cv::Point2f centre = 0.25f * (marker[0] + marker[1] + marker[2] + marker[3]);
    std::vector<cv::Point> outline;
    for (const cv::Point2f& corner : marker) {
      const cv::Point2f p = centre + (corner - centre) * static_cast<float>(grow);
      outline.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    }
    // The paper's level just outside the painted area, sampled along its outline.
    double sum = 0.0;
    int samples = 0;
    for (int i = 0; i < 4; ++i) {
      const cv::Point2f a = centre + (marker[i] - centre) * static_cast<float>(grow);
      const cv::Point2f b = centre + (marker[(i + 1) % 4] - centre) * static_cast<float>(grow);
      for (double t = 0.1; t < 0.95; t += 0.1) {
        const cv::Point q(static_cast<int>(std::lround(a.x + t * (b.x - a.x))),
                          static_cast<int>(std::lround(a.y + t * (b.y - a.y))));
        if (q.x < 0 || q.y < 0 || q.x >= gray.cols || q.y >= gray.rows) continue;
        sum += gray.at<std::uint8_t>(q);
        ++samples;
      }
    }
    if (samples == 0) continue;
    cv::fillConvexPoly(painted, outline, cv::Scalar(sum / samples), cv::LINE_8);
  }
  return painted;
}

}  // namespace

std::optional<int> charuco_dictionary_from_name(std::string_view name) {
  std::string wanted = upper(name);
  if (wanted.rfind("DICT_", 0) != 0) wanted = "DICT_" + wanted;
  for (const auto& [known, value] : kDictionaries) {
    if (upper(known) == wanted) return value;
  }
  return std::nullopt;
}

std::string charuco_dictionary_name(int dictionary) {
  for (const auto& [known, value] : kDictionaries) {
    if (value == dictionary) return known;
  }
  return "DICT_" + std::to_string(dictionary);
}

std::string charuco_dictionary_names() {
  std::string names;
  for (const auto& entry : kDictionaries) {
    names += std::string(names.empty() ? "" : ", ") + entry.first;
  }
  return names;
}

cv::Ptr<cv::aruco::CharucoBoard> opencv_charuco_board(const BoardSpec& board) {
  return cv::aruco::CharucoBoard::create(
      board.inner_cols + 1, board.inner_rows + 1, static_cast<float>(board.square_m),
      static_cast<float>(board.marker_m), cv::aruco::getPredefinedDictionary(board.dictionary));
}

int charuco_canonical_id(const BoardSpec& board, int opencv_corner_id) {
  const int col = opencv_corner_id % board.inner_cols;
  const int row_from_top = opencv_corner_id / board.inner_cols;
  return (board.inner_rows - 1 - row_from_top) * board.inner_cols + col;
}

cv::Point3d charuco_point_in_board_frame(const BoardSpec& board, const cv::Point3f& opencv_m) {
  // OpenCV's corner (c, r) from the top sits at ((c + 1) s, (r + 1) s, 0).
  return {opencv_m.x - board.square_m, board.inner_rows * board.square_m - opencv_m.y, -opencv_m.z};
}

BoardDetection detect_charuco_board(const cv::Mat& gray, const BoardSpec& board) {
  BoardDetection detection;
  const cv::Ptr<cv::aruco::CharucoBoard> cv_board = opencv_charuco_board(board);
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  const cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  cv::aruco::detectMarkers(gray, cv_board->dictionary, marker_corners, marker_ids, parameters,
                           rejected);
  if (marker_ids.empty()) return detection;
  // Markers missed at first are looked for again where the board says they must be.
  cv::aruco::refineDetectedMarkers(gray, cv_board, marker_corners, marker_ids, rejected);
  std::vector<cv::Point2f> corners;
  std::vector<int> opencv_ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, cv_board, corners,
                                       opencv_ids);
  if (corners.empty()) return detection;
  double marker_side_px = 0.0;
  for (const std::vector<cv::Point2f>& marker : marker_corners) {
    for (int i = 0; i < 4; ++i) marker_side_px += cv::norm(marker[i] - marker[(i + 1) % 4]);
  }
  marker_side_px /= 4.0 * static_cast<double>(marker_corners.size());
  const double square_px = marker_side_px * board.square_m / board.marker_m;
  const int half_window = std::clamp(static_cast<int>(0.4 * square_px), 2, 11);
  cv::cornerSubPix(without_markers(gray, marker_corners, board), corners,
                   cv::Size(half_window, half_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 0.001));
  detection.found = true;
  detection.collinear = cv::aruco::testCharucoCornersCollinear(cv_board, opencv_ids);
  detection.corners = std::move(corners);
  for (const int id : opencv_ids) detection.ids.push_back(charuco_canonical_id(board, id));
  const EdgeSharpness sharpness = measure_edge_sharpness(gray, detection.view(), board);
  detection.edge_width_px = sharpness.edge_width_px;
  detection.contrast_grey = sharpness.contrast_grey;
  return detection;
}

}  // namespace handgrid::calibration
