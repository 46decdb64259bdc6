// Left/right split of the candidate cells by seeded weighted 2-means.
#include "algorithms/tracker/hand_candidates.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace handgrid::tracker {
namespace {

constexpr float kPrior = 0.05f;

// Likelihood 1 at a cell and 0.5 at its six face neighbours, so the refined mean is the cell
// centre itself.
void add_blob(const GridSpec& grid, std::vector<float>& likelihood, int ix, int iy, int iz) {
  likelihood[grid.cell_index(ix, iy, iz)] = 1.f;
  const int offsets[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& d : offsets) likelihood[grid.cell_index(ix + d[0], iy + d[1], iz + d[2])] = 0.5f;
}

// A smooth blob around a continuous position, as a hand moving between cell centres gives.
void add_gaussian(const GridSpec& grid, std::vector<float>& likelihood, const cv::Vec3d& centre_m) {
  for (int cell = 0; cell < grid.cell_count(); ++cell) {
    const double d2 = cv::norm(grid.cell_centre_m(cell) - centre_m, cv::NORM_L2SQR);
    likelihood[cell] =
        std::max(likelihood[cell], static_cast<float>(std::exp(-d2 / (2 * 0.03 * 0.03))));
  }
}

void expect_near(const cv::Vec3d& actual, const cv::Vec3d& expected, double tolerance_m) {
  EXPECT_LT(cv::norm(actual - expected), tolerance_m)
      << "actual " << actual << " expected " << expected;
}

TEST(TrackerHandSplit, TwoSeparatedBlobsGiveTheirCentres) {
  const GridSpec grid;
  std::vector<float> likelihood(grid.cell_count(), 0.f);
  // Cell (4, 3, 1) is centred at (0.525, 0.075, 0.075), cell (15, 6, 2) at (1.075, 0.225, 0.125).
  add_blob(grid, likelihood, 4, 3, 1);
  add_blob(grid, likelihood, 15, 6, 2);
  HandCandidates candidates(grid);
  const HandObservations hands = candidates.split(likelihood, kPrior, {});
  EXPECT_EQ(candidates.candidate_count(), 14u);
  ASSERT_TRUE(hands.left.present);
  ASSERT_TRUE(hands.right.present);
  expect_near(hands.left.position_m, {0.525, 0.075, 0.075}, 1e-9);
  expect_near(hands.right.position_m, {1.075, 0.225, 0.125}, 1e-9);
  EXPECT_DOUBLE_EQ(hands.left.mass, 4.0);
  EXPECT_FLOAT_EQ(hands.left.peak_likelihood, 1.f);
}

TEST(TrackerHandSplit, IdentitiesFollowSeedsNotXOrder) {
  const GridSpec grid;
  std::vector<float> likelihood(grid.cell_count(), 0.f);
  add_blob(grid, likelihood, 4, 3, 1);
  add_blob(grid, likelihood, 15, 6, 2);
  HandCandidates candidates(grid);
  // The tracks say the hands have crossed: the left hand is the one at larger x.
  const HandObservations hands =
      candidates.split(likelihood, kPrior, {cv::Vec3d(1.05, 0.2, 0.1), cv::Vec3d(0.55, 0.1, 0.1)});
  expect_near(hands.left.position_m, {1.075, 0.225, 0.125}, 1e-9);
  expect_near(hands.right.position_m, {0.525, 0.075, 0.075}, 1e-9);
}

TEST(TrackerHandSplit, OneBlobIsOneHandNamedBySide) {
  const GridSpec grid;
  std::vector<float> likelihood(grid.cell_count(), 0.f);
  add_blob(grid, likelihood, 15, 6, 2);
  HandCandidates candidates(grid);
  const HandObservations hands = candidates.split(likelihood, kPrior, {});
  EXPECT_FALSE(hands.left.present);
  ASSERT_TRUE(hands.right.present);
  expect_near(hands.right.position_m, {1.075, 0.225, 0.125}, 1e-9);
  // Near the left track it is the left hand, whichever side of the midline it is on.
  const HandObservations tracked =
      candidates.split(likelihood, kPrior, {cv::Vec3d(1.0, 0.2, 0.1), std::nullopt});
  EXPECT_TRUE(tracked.left.present);
  EXPECT_FALSE(tracked.right.present);
}

TEST(TrackerHandSplit, NothingAboveThePriorIsNoHand) {
  const GridSpec grid;
  std::vector<float> likelihood(grid.cell_count(), kPrior);
  HandCandidates candidates(grid);
  const HandObservations hands = candidates.split(likelihood, kPrior, {});
  EXPECT_FALSE(hands.left.present);
  EXPECT_FALSE(hands.right.present);
}

TEST(TrackerHandSplit, HandsPassingCloseNeverSwap) {
  const GridSpec grid;
  HandCandidates candidates(grid);
  // The left hand moves right along y = 0.05 while the right hand moves left along y = 0.15;
  // at the crossing (x = 0.85) they are only 0.1 m apart.
  const int frames = 41;
  HandSeeds seeds;
  for (int frame = 0; frame < frames; ++frame) {
    const double s = static_cast<double>(frame) / (frames - 1);
    const cv::Vec3d left_truth(0.5 + 0.7 * s, 0.05, 0.1);
    const cv::Vec3d right_truth(1.2 - 0.7 * s, 0.15, 0.1);
    std::vector<float> likelihood(grid.cell_count(), 0.f);
    add_gaussian(grid, likelihood, left_truth);
    add_gaussian(grid, likelihood, right_truth);
    const HandObservations hands = candidates.split(likelihood, kPrior, seeds);
    ASSERT_TRUE(hands.left.present && hands.right.present) << "frame " << frame;
    EXPECT_LT(cv::norm(hands.left.position_m - left_truth), 0.035) << "frame " << frame;
    EXPECT_LT(cv::norm(hands.right.position_m - right_truth), 0.035) << "frame " << frame;
    seeds = {hands.left.position_m, hands.right.position_m};
  }
}

}  // namespace
}  // namespace handgrid::tracker
