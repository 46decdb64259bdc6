// Whether an intrinsic calibration is good enough to track with, and if not what to do next.
#pragma once

#include "algorithms/calibration/coverage.hpp"
#include "algorithms/calibration/intrinsics.hpp"

#include <string>
#include <vector>

namespace handgrid::calibration {

struct IntrinsicVerdictLimits {
  int min_views = 10;
  int min_views_per_region = 2;  // each of the nine regions of the image
  double min_tilt_rad = 0.35;    // about 20 degrees: needed to separate focal length and depth
  int min_tilted_views = 3;
  double max_rms_px = 1.0;           // a fit of sharp webcam views reaches 0.2-0.6 px
  double outlier_view_factor = 3.0;  // view RMS over this times the median (and over max_rms_px)
};

enum class IntrinsicVerdictKind {
  good,
  collect_more_views,  // too few views, uncovered regions or no tilted views
  poor_fit,            // enough views but they disagree: drop the named outliers, re-collect
};

struct IntrinsicVerdict {
  IntrinsicVerdictKind kind = IntrinsicVerdictKind::collect_more_views;
  std::vector<std::string> missing_regions;  // CoverageMap::region_names() entries
  std::vector<int> outlier_views;            // indices into the fitted views
  std::vector<std::string> reasons;          // one sentence each, for the integrator
};

const char* verdict_kind_text(IntrinsicVerdictKind kind);

// fit may be null when too few views were accepted to fit at all.
IntrinsicVerdict judge_intrinsics(const IntrinsicFit* fit, int accepted_views,
                                  const CoverageMap& coverage,
                                  const IntrinsicVerdictLimits& limits = {});

}  // namespace handgrid::calibration
