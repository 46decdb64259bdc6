// Kinematic features and zone activations on trajectories whose derivatives are known exactly.
#include "algorithms/recognition/centred_filter.hpp"
#include "algorithms/recognition/feature_normalisation.hpp"
#include "algorithms/recognition/gap_bridge.hpp"
#include "algorithms/recognition/resampling.hpp"
#include "algorithms/recognition/workflow_features.hpp"

#include <gtest/gtest.h>

namespace {

using namespace handgrid::recognition;

const std::vector<ZoneBox> kZones = {
    {"cube_vendor", {1.0, 0.0, 0.0}, {1.4, 0.4, 0.2}},
    {"bolt_box", {0.3, 0.0, 0.0}, {0.5, 0.2, 0.2}},
    {"tower", {0.7, 0.0, 0.0}, {0.9, 0.3, 0.3}},
};

std::vector<std::optional<cv::Vec3d>> line(int frames, const cv::Vec3d& start_m,
                                           const cv::Vec3d& velocity_m_s, double fps) {
  std::vector<std::optional<cv::Vec3d>> p;
  for (int t = 0; t < frames; ++t) p.emplace_back(start_m + velocity_m_s * (t / fps));
  return p;
}

TEST(SmoothedDerivative, WeightsOfHalfWidthOne) {
  // Binomial (1 2 1)/4 convolved with (-1 0 1) * fps/2 at 60 Hz: (-1 -2 0 2 1) * 7.5.
  const auto w = smoothed_derivative_weights(1, 60.0);
  ASSERT_EQ(w.size(), 5u);
  const double expected[] = {-7.5, -15.0, 0.0, 15.0, 7.5};
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(w[static_cast<std::size_t>(i)], expected[i]);
}

TEST(CentredFilter, ClampsAtBothEnds) {
  CentredFilter f({1.0, 1.0, 1.0});
  std::vector<cv::Vec3d> out;
  for (const double x : {1.0, 2.0, 4.0}) f.push({x, 0, 0}, out);
  ASSERT_EQ(out.size(), 2u);  // output 2 waits for its right neighbour
  f.finish(out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[0][0], 1 + 1 + 2);
  EXPECT_DOUBLE_EQ(out[1][0], 1 + 2 + 4);
  EXPECT_DOUBLE_EQ(out[2][0], 2 + 4 + 4);
}

TEST(GapBridge, InterpolatesAShortGapAndHoldsThenRampsALongOne) {
  GapBridge bridge(2);
  std::vector<cv::Vec3d> out;
  const std::vector<std::optional<cv::Vec3d>> in = {
      cv::Vec3d(0, 0, 0), std::nullopt, std::nullopt, cv::Vec3d(3, 0, 0),
      std::nullopt,       std::nullopt, std::nullopt, cv::Vec3d(9, 0, 0)};
  for (const auto& p : in) bridge.push(p, out);
  bridge.finish(out);
  const double expected[] = {0, 1, 2, 3, 3, 5, 7, 9};
  ASSERT_EQ(out.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(out[static_cast<std::size_t>(i)][0], expected[i]);
}

TEST(WorkflowFeatures, ConstantVelocityHasNoAccelerationOrJerk) {
  const FeatureDefinition d = default_feature_definition();
  const cv::Vec3d v_m_s(0.3, -0.2, 0.1);
  const auto left = line(120, {0.6, 0.1, 0.1}, v_m_s, 60.0);
  const auto right = line(120, {1.1, 0.1, 0.1}, -v_m_s, 60.0);
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  ASSERT_EQ(f.rows(), 23);
  ASSERT_EQ(f.cols(), 120);
  // Away from the clamped ends the smoothed differences are exact for a line.
  for (int t = 20; t < 100; ++t) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(f(i, t), v_m_s[i], 1e-9);        // left velocity
      EXPECT_NEAR(f(3 + i, t), 0.0, 1e-6);         // left acceleration
      EXPECT_NEAR(f(6 + i, t), 0.0, 1e-4);         // left jerk
      EXPECT_NEAR(f(11 + i, t), -v_m_s[i], 1e-9);  // right velocity
    }
  }
}

TEST(WorkflowFeatures, ConstantAccelerationIsExact) {
  FeatureDefinition d = default_feature_definition();
  const double a_m_s2 = 2.0;
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 120; ++t) {
    const double s = t / 60.0;
    left.emplace_back(cv::Vec3d(0.5 * a_m_s2 * s * s, 0, 0));
    right.emplace_back(cv::Vec3d(1.2, 0.1, 0.1));
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  for (int t = 20; t < 100; ++t) {
    EXPECT_NEAR(f(0, t), a_m_s2 * t / 60.0, 1e-9);  // central differences are exact on parabolas
    EXPECT_NEAR(f(3, t), a_m_s2, 1e-6);
    EXPECT_NEAR(f(6, t), 0.0, 1e-3);
  }
}

TEST(WorkflowFeatures, AMissingFrameChangesNothingOnALine) {
  const FeatureDefinition d = default_feature_definition();
  const auto full = line(90, {0.6, 0.1, 0.1}, {0.2, 0.1, 0.0}, 60.0);
  auto gappy = full;
  gappy[45].reset();
  const auto still = line(90, {1.2, 0.1, 0.1}, {0, 0, 0}, 60.0);
  const Eigen::MatrixXd a = workflow_features(d, kZones, full, still);
  const Eigen::MatrixXd b = workflow_features(d, kZones, gappy, still);
  EXPECT_NEAR((a - b).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

TEST(WorkflowFeatures, ZoneActivationPerHand) {
  const FeatureDefinition d = default_feature_definition();
  // Left in the bolt box, right in the tower: left zones (bolt_box, tower) then right zones
  // (cube_vendor, bolt_box, tower) after each hand's nine kinematic rows.
  const auto left = line(30, {0.4, 0.1, 0.1}, {0, 0, 0}, 60.0);
  const auto right = line(30, {0.8, 0.1, 0.1}, {0, 0, 0}, 60.0);
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  EXPECT_EQ(f(9, 10), 1.0);
  EXPECT_EQ(f(10, 10), 0.0);
  EXPECT_EQ(f(20, 10), 0.0);
  EXPECT_EQ(f(21, 10), 0.0);
  EXPECT_EQ(f(22, 10), 1.0);
}

TEST(WorkflowFeatures, ZoneDwellCountsSecondsSinceEntering) {
  FeatureDefinition d = default_feature_definition();
  d.zone_dwell = true;
  d.zone_dwell_cap_s = 0.25;  // 15 frames
  ASSERT_EQ(d.dimension(), 28);
  // The right hand enters the tower at frame 10 and stays.
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 40; ++t) {
    left.emplace_back(cv::Vec3d(0.6, -0.05, 0.1));
    right.emplace_back(t < 10 ? cv::Vec3d(1.2, -0.05, 0.1) : cv::Vec3d(0.8, 0.1, 0.1));
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  // Right block from row 13: nine kinematic rows, three activations, then three dwell rows.
  const int right_tower_dwell = 13 + 9 + 3 + 2;
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 9), 0.0);
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 10), 1.0 / 60.0);
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 14), 5.0 / 60.0);
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 39), 0.25);  // capped
  EXPECT_DOUBLE_EQ(f(13 + 9 + 3, 20), 0.0);          // never in the cube vendor
}

TEST(WorkflowFeatures, ZoneDwellStartsAtTheCapForAPalmAlreadyInside) {
  FeatureDefinition d = default_feature_definition();
  d.zone_dwell = true;
  d.zone_dwell_cap_s = 0.25;
  d.zone_dwell_start_at_cap = true;
  // The right hand starts in the tower, leaves at frame 5 and comes back at frame 10.
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 20; ++t) {
    left.emplace_back(cv::Vec3d(0.6, -0.05, 0.1));
    const bool away = t >= 5 && t < 10;
    right.emplace_back(away ? cv::Vec3d(1.2, -0.05, 0.1) : cv::Vec3d(0.8, 0.1, 0.1));
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  const int right_tower_dwell = 13 + 9 + 3 + 2;
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 0), 0.25);
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 4), 0.25);
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 7), 0.0);
  EXPECT_DOUBLE_EQ(f(right_tower_dwell, 12), 3.0 / 60.0);  // a real arrival counts from 0
}

TEST(WorkflowFeatures, ZoneRiseIsHeightAboveTheLowestPointSinceEntering) {
  FeatureDefinition d = default_feature_definition();
  d.zone_rise = true;
  d.zone_rise_smoothing_s = 0.0;
  ASSERT_EQ(d.dimension(), 9 + 2 * 2 + 9 + 3 * 2);
  // The right hand enters the tower at 0.20 m, goes down 1 cm a frame to 0.15 m (frame 5), then
  // up 0.5 cm a frame to 0.18 m (frame 11) and stays; it leaves at frame 20 and comes back at
  // 25 at 0.25 m.
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 30; ++t) {
    left.emplace_back(cv::Vec3d(0.6, -0.05, 0.1));
    double z = t <= 5 ? 0.20 - 0.01 * t : std::min(0.15 + 0.005 * (t - 5), 0.18);
    cv::Vec3d p(0.8, 0.1, z);
    if (t >= 20) p = t < 25 ? cv::Vec3d(1.2, -0.05, 0.1) : cv::Vec3d(0.8, 0.1, 0.25);
    right.emplace_back(p);
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  // Right block from row 13: nine kinematic rows, three activations, then three rise rows.
  const int right_tower_rise = 13 + 9 + 3 + 2;
  EXPECT_NEAR(f(right_tower_rise, 0), 0.0, 1e-12);
  EXPECT_NEAR(f(right_tower_rise, 5), 0.0, 1e-12);  // still going down: always the lowest
  EXPECT_NEAR(f(right_tower_rise, 7), 0.01, 1e-12);
  EXPECT_NEAR(f(right_tower_rise, 15), 0.03, 1e-12);
  EXPECT_NEAR(f(right_tower_rise, 22), 0.0, 1e-12);  // outside
  EXPECT_NEAR(f(right_tower_rise, 27), 0.0, 1e-12);  // back in: a new lowest point
  EXPECT_NEAR(f(13 + 9 + 3 + 1, 15), 0.0, 1e-12);    // never in the bolt box
}

TEST(WorkflowFeatures, ZoneRiseSmoothsTheHeightFirst) {
  FeatureDefinition d = default_feature_definition();
  d.zone_rise = true;
  d.zone_rise_smoothing_s = 1.0 / 60.0;  // weight exp(-1) on the previous smoothed height
  // The right hand rests in the tower at 0.10 m and steps up to 0.12 m at frame 10.
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 13; ++t) {
    left.emplace_back(cv::Vec3d(0.6, -0.05, 0.1));
    right.emplace_back(cv::Vec3d(0.8, 0.1, t < 10 ? 0.10 : 0.12));
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  const int right_tower_rise = 13 + 9 + 3 + 2;
  const double keep = std::exp(-1.0);
  EXPECT_NEAR(f(right_tower_rise, 9), 0.0, 1e-12);
  EXPECT_NEAR(f(right_tower_rise, 10), 0.02 * (1.0 - keep), 1e-12);
  EXPECT_NEAR(f(right_tower_rise, 11), 0.02 * (1.0 - keep * keep), 1e-12);
}

TEST(ZoneBox, SignedDistanceIsPositiveInsideNegativeOutside) {
  const ZoneBox box{"b", {0.0, 0.0, 0.0}, {1.0, 2.0, 3.0}};
  EXPECT_DOUBLE_EQ(box.signed_distance({0.5, 1.0, 1.0}), 0.5);  // nearest face x
  EXPECT_DOUBLE_EQ(box.signed_distance({0.9, 1.0, 1.0}), 0.1);
  EXPECT_DOUBLE_EQ(box.signed_distance({1.3, 1.0, 1.0}), -0.3);
  EXPECT_NEAR(box.signed_distance({1.3, 2.4, 1.0}), -0.5, 1e-12);  // to the edge: 0.3, 0.4
}

TEST(WorkflowFeatures, SoftZoneEdgeGradesTheActivationAcrossTheSurface) {
  FeatureDefinition d = default_feature_definition();
  d.zone_soft_edge_m = 0.02;
  // The left hand crosses the bolt box's face x = 0.5 (y, z well inside), from 0.53 to 0.47 m.
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 7; ++t) {
    left.emplace_back(cv::Vec3d(0.53 - 0.01 * t, 0.1, 0.1));
    right.emplace_back(cv::Vec3d(1.2, -0.05, 0.1));
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  const int left_in_bolt_box = 9;
  EXPECT_NEAR(f(left_in_bolt_box, 0), 0.0, 1e-12);   // 3 cm outside
  EXPECT_NEAR(f(left_in_bolt_box, 2), 0.25, 1e-12);  // 1 cm outside
  EXPECT_NEAR(f(left_in_bolt_box, 3), 0.5, 1e-12);   // on the face
  EXPECT_NEAR(f(left_in_bolt_box, 4), 0.75, 1e-12);
  EXPECT_NEAR(f(left_in_bolt_box, 6), 1.0, 1e-12);
  d.zone_soft_edge_m = 0.0;  // as earlier builds: 0/1
  const Eigen::MatrixXd hard = workflow_features(d, kZones, left, right);
  EXPECT_DOUBLE_EQ(hard(left_in_bolt_box, 2), 0.0);
  EXPECT_DOUBLE_EQ(hard(left_in_bolt_box, 4), 1.0);
}

TEST(WorkflowFeatures, StillnessClockCountsSecondsWithinTheRadius) {
  FeatureDefinition d = default_feature_definition();
  d.stillness = true;
  d.stillness_radius_m = 0.03;
  d.stillness_cap_s = 0.5;        // 30 frames
  d.stillness_smoothing_s = 0.0;  // the raw positions, so that the counts are exact
  ASSERT_EQ(d.dimension(), 9 + 2 + 1 + 9 + 3 + 1);
  // The left hand rests (at the cap from its first position), jitters by 2 cm at frames 10-19
  // (within the radius: still), then moves 5 cm at frame 40 and rests there. The right hand
  // moves 1 cm a frame for 20 frames (never still: each frame leaves the last anchor's radius
  // after at most 3 frames), then rests.
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 100; ++t) {
    const double jitter = t >= 10 && t < 20 && t % 2 == 0 ? 0.02 : 0.0;
    left.emplace_back(cv::Vec3d(0.6 + jitter, -0.05, t < 40 ? 0.1 : 0.15));
    right.emplace_back(cv::Vec3d(1.2 + 0.01 * std::min(t, 20), -0.05, 0.1));
  }
  const Eigen::MatrixXd f = workflow_features(d, kZones, left, right);
  const int left_still = 11;
  const int right_still = 12 + 12;
  EXPECT_EQ(d.dimension_names()[left_still], "left_seconds_still");
  EXPECT_EQ(d.dimension_names()[right_still], "right_seconds_still");
  EXPECT_DOUBLE_EQ(f(left_still, 0), 0.5);   // a stream starts with the hand settled
  EXPECT_DOUBLE_EQ(f(left_still, 15), 0.5);  // 2 cm of jitter is not a move
  EXPECT_DOUBLE_EQ(f(left_still, 40), 0.0);  // 5 cm is: the clock restarts
  EXPECT_DOUBLE_EQ(f(left_still, 52), 12.0 / 60.0);
  EXPECT_DOUBLE_EQ(f(left_still, 90), 0.5);  // capped
  for (int t = 5; t <= 20; ++t) EXPECT_LT(f(right_still, t), 4.0 / 60.0) << t;
  EXPECT_DOUBLE_EQ(f(right_still, 50), 0.5);
}

TEST(WorkflowFeatures, WithoutStillnessTheVectorIsUnchanged) {
  FeatureDefinition with = default_feature_definition();
  with.stillness = true;
  const FeatureDefinition without = default_feature_definition();
  std::vector<std::optional<cv::Vec3d>> left, right;
  for (int t = 0; t < 40; ++t) {
    left.emplace_back(cv::Vec3d(0.4, 0.1, 0.1 + 0.001 * t));
    right.emplace_back(cv::Vec3d(0.8, 0.1, 0.2 - 0.002 * t));
  }
  const Eigen::MatrixXd a = workflow_features(with, kZones, left, right);
  const Eigen::MatrixXd b = workflow_features(without, kZones, left, right);
  ASSERT_EQ(a.rows(), b.rows() + 2);
  EXPECT_EQ(a.block(0, 0, 11, a.cols()), b.block(0, 0, 11, b.cols()));
  EXPECT_EQ(a.block(12, 0, 12, a.cols()), b.block(11, 0, 12, b.cols()));
}

TEST(WorkflowFeatureStream, EmitsEachFrameLookaheadFramesLater) {
  const FeatureDefinition d = default_feature_definition();
  ASSERT_EQ(d.lookahead_frames(), 2 + 3 * 3);
  WorkflowFeatureStream stream(d, kZones);
  std::vector<FeatureVector> out;
  for (int t = 0; t < 30; ++t) {
    stream.push(cv::Vec3d(0.6, 0.1, 0.1), cv::Vec3d(1.1, 0.1, 0.1), out);
    EXPECT_EQ(static_cast<int>(out.size()), std::max(0, t + 1 - d.lookahead_frames()));
  }
  stream.finish(out);
  EXPECT_EQ(out.size(), 30u);
}

TEST(WorkflowFeatureStream, MissingZoneIsNamed) {
  const FeatureDefinition d = default_feature_definition();
  const std::vector<ZoneBox> no_tower(kZones.begin(), kZones.begin() + 2);
  try {
    WorkflowFeatureStream stream(d, no_tower);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'tower'"), std::string::npos);
  }
}

TEST(FeatureNormalisation, StandardisesEachDimension) {
  Eigen::MatrixXd x(2, 4);
  x << 1, 2, 3, 4,  //
      5, 5, 5, 5;
  const auto n = FeatureNormalisation::fit({x});
  EXPECT_DOUBLE_EQ(n.mean[0], 2.5);
  EXPECT_DOUBLE_EQ(n.scale[0], std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(n.scale[1], 1.0);  // constant: unit scale
  EXPECT_NEAR(n.apply(x)(0, 3), 1.5 / std::sqrt(1.25), 1e-12);
}

TEST(Resampling, ThirtyHertzToSixty) {
  const std::vector<std::int64_t> t_us = {0, 33333, 66667};
  const std::vector<std::optional<cv::Vec3d>> p = {cv::Vec3d(0, 0, 0), cv::Vec3d(1, 0, 0),
                                                   std::nullopt};
  const ResampledTrack r = resample(t_us, p, 60.0);
  ASSERT_EQ(r.positions_m.size(), 5u);  // 0, 16.7, 33.3, 50, 66.7 ms
  EXPECT_NEAR((*r.positions_m[1])[0], 0.5, 1e-3);
  EXPECT_NEAR((*r.positions_m[2])[0], 1.0, 1e-3);
  EXPECT_FALSE(r.positions_m[3].has_value());  // next to the missing row
  EXPECT_EQ(r.frame_of_input, (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_FALSE(is_at_rate(t_us, 60.0));
  EXPECT_TRUE(is_at_rate({0, 16667, 33333, 50000}, 60.0));
}

}  // namespace
