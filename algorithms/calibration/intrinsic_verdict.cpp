// A fit is good only when it is both well supported (views, coverage, tilt) and consistent (RMS);
// missing support is reported first because more views also fix most bad fits.
#include "algorithms/calibration/intrinsic_verdict.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace handgrid::calibration {

const char* verdict_kind_text(IntrinsicVerdictKind kind) {
  switch (kind) {
    case IntrinsicVerdictKind::good:
      return "good";
    case IntrinsicVerdictKind::collect_more_views:
      return "collect more views";
    case IntrinsicVerdictKind::poor_fit:
      return "poor fit";
  }
  return "unknown";
}

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? " and " : ", ";
    text += items[i];
  }
  return text;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

IntrinsicVerdict judge_intrinsics(const IntrinsicFit* fit, int accepted_views,
                                  const CoverageMap& coverage,
                                  const IntrinsicVerdictLimits& limits) {
  IntrinsicVerdict verdict;
  std::ostringstream text;
  if (accepted_views < limits.min_views) {
    text << "only " << accepted_views << " usable views, at least " << limits.min_views
         << " are needed";
    verdict.reasons.push_back(text.str());
  }
  for (int region = 0; region < 9; ++region) {
    if (coverage.views_in_region(region) < limits.min_views_per_region) {
      verdict.missing_regions.push_back(
          CoverageMap::region_names()[static_cast<std::size_t>(region)]);
    }
  }
  if (!verdict.missing_regions.empty()) {
    verdict.reasons.push_back("hold the board in the " + joined(verdict.missing_regions) +
                              " of the image (fewer than " +
                              std::to_string(limits.min_views_per_region) + " views there)");
  }
  if (fit != nullptr) {
    const auto tilted =
        std::count_if(fit->board_rvec.begin(), fit->board_rvec.end(),
                      [&](const cv::Vec3d& r) { return board_tilt_rad(r) >= limits.min_tilt_rad; });
    if (tilted < limits.min_tilted_views) {
      text.str("");
      text << "only " << tilted << " views tilt the board by "
           << std::lround(limits.min_tilt_rad * 180.0 / CV_PI) << " degrees or more, "
           << limits.min_tilted_views << " are needed (tilt it toward each side)";
      verdict.reasons.push_back(text.str());
    }
  }
  if (!verdict.reasons.empty()) {
    verdict.kind = IntrinsicVerdictKind::collect_more_views;
    return verdict;
  }

  const double typical_px = median(fit->view_rms_px);
  for (std::size_t i = 0; i < fit->view_rms_px.size(); ++i) {
    const double rms = fit->view_rms_px[i];
    if (rms > limits.max_rms_px && rms > limits.outlier_view_factor * typical_px) {
      verdict.outlier_views.push_back(static_cast<int>(i));
    }
  }
  if (fit->rms_px > limits.max_rms_px || !verdict.outlier_views.empty()) {
    text.str("");
    text.precision(2);
    text << std::fixed << "reprojection error " << fit->rms_px << " px (good is under "
         << limits.max_rms_px << " px)";
    if (!verdict.outlier_views.empty()) {
      text << "; " << verdict.outlier_views.size()
           << " views disagree with the rest: remove them or retake them sharper";
    } else {
      text << ": the views disagree (blur, a bent board or a rolling-shutter wobble)";
    }
    verdict.reasons.push_back(text.str());
    verdict.kind = IntrinsicVerdictKind::poor_fit;
    return verdict;
  }
  verdict.kind = IntrinsicVerdictKind::good;
  return verdict;
}

}  // namespace handgrid::calibration
