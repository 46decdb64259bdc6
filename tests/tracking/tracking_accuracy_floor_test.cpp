// A loose accuracy floor of the whole tracker, float and integer path, on 1.5 s of a simulated
// recording (seed 102, camera layout 1, skin tone 3). The targets of issue 4 are measured on
// longer, unseen recordings: docs/accuracy.md.
#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/tracking_accuracy.hpp"
#include "formats/recording.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

TrackingAccuracy track_and_score(bool fixed_point) {
  const auto recording = formats::RecordingReader::open(HANDGRID_TRACKING_RECORDING);
  TrackerConfig config;
  config.fixed_point = fixed_point;
  HandTracker tracker(recording.calibration(), config, SkinModel::default_model());
  TrackingAccuracyAccumulator accuracy(config.grid);
  const auto& frames = recording.frames();
  EXPECT_EQ(recording.truth().size(), frames.size());
  for (std::size_t i = 0; i < frames.size() && i < recording.truth().size(); ++i) {
    const TrackedHands hands = tracker.update(
        {recording.read_image(0, frames[i].frame), recording.read_image(1, frames[i].frame)},
        frames[i].t_us);
    HandPairSample sample;
    sample.left_truth_m = recording.truth()[i].left_m;
    sample.right_truth_m = recording.truth()[i].right_m;
    if (hands.left.valid) sample.left_estimate_m = hands.left.position_m;
    if (hands.right.valid) sample.right_estimate_m = hands.right.position_m;
    accuracy.add(sample);
  }
  return accuracy.result();
}

void expect_floor(const TrackingAccuracy& a) {
  for (const HandAccuracy* hand : {&a.left, &a.right}) {
    EXPECT_GT(hand->frames_in_volume, 60);
    EXPECT_GE(hand->valid_fraction(), 0.95);  // the first two frame pairs start the tracks
    EXPECT_LE(hand->rmse_3d_m, 0.03);
    for (int axis = 0; axis < 3; ++axis) EXPECT_LE(hand->error_std_m[axis], 0.01);
  }
  EXPECT_EQ(a.swaps, 0);
}

TEST(TrackingAccuracyFloor, FloatReference) { expect_floor(track_and_score(false)); }
TEST(TrackingAccuracyFloor, IntegerPath) { expect_floor(track_and_score(true)); }

}  // namespace
}  // namespace handgrid::tracker
