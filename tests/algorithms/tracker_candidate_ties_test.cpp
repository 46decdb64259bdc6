// The candidate stage must not turn the last-bit differences between the integer path's and the
// float reference's cell likelihoods (up to 2.5 / 65536) into different hand positions.
#include "algorithms/tracker/hand_candidates.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

constexpr float kLastBits = 2.0f / 65536.0f;

// One hand along x at y index 4, z index 2: two equally likely cells with a weaker one on
// either side. Which of the two is the peak decides the position by about 2 cm.
std::vector<float> ridge(const GridSpec& grid, float first_peak, float second_peak) {
  std::vector<float> likelihood(static_cast<std::size_t>(grid.cell_count()), 0.f);
  likelihood[grid.cell_index(4, 4, 2)] = 0.5f;
  likelihood[grid.cell_index(5, 4, 2)] = first_peak;
  likelihood[grid.cell_index(6, 4, 2)] = second_peak;
  likelihood[grid.cell_index(7, 4, 2)] = 0.5f;
  return likelihood;
}

TEST(TrackerCandidateTies, LastBitDifferencesBetweenEqualPeaksGiveTheSamePosition) {
  const GridSpec grid;
  HandCandidates candidates(grid);
  const HandObservations first_higher =
      candidates.split(ridge(grid, 0.9f + kLastBits, 0.9f), 0.05f, {});
  const HandObservations second_higher =
      candidates.split(ridge(grid, 0.9f, 0.9f + kLastBits), 0.05f, {});
  ASSERT_TRUE(first_higher.left.present);
  ASSERT_TRUE(second_higher.left.present);
  EXPECT_FALSE(first_higher.right.present);
  EXPECT_LT(cv::norm(first_higher.left.position_m - second_higher.left.position_m), 1e-4)
      << first_higher.left.position_m << " vs " << second_higher.left.position_m;
}

}  // namespace
}  // namespace handgrid::tracker
