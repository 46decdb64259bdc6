// The console's `grid`: the likelihoods summarised into the snapshot's top view, and drawn.
#include "daemon/console/grid_command.hpp"
#include "daemon/pipeline/grid_top_view.hpp"

#include <gtest/gtest.h>

namespace handgrid::daemon {
namespace {

// A 4 x 2 x 2 grid of 10 cm cells; cells numbered x fastest, then y, then z.
tracker::GridSpec small_grid() {
  tracker::GridSpec grid;
  grid.origin_m = {0, 0, 0};
  grid.size_m = {0.4, 0.2, 0.2};
  grid.step_m = 0.1;
  return grid;
}

TEST(GridTopView, EachColumnShowsItsLargestLikelihoodOverZ) {
  std::vector<float> likelihood(16, 0.0f);
  likelihood[0] = 0.2f;      // x0 y0 z0
  likelihood[8] = 1.0f;      // x0 y0 z1: the column's maximum
  likelihood[4 + 3] = 0.5f;  // x3 y1 z0
  GridTopView view;
  summarise_top_view(small_grid(), likelihood, view);
  ASSERT_EQ(view.columns, 4);
  ASSERT_EQ(view.rows, 2);
  EXPECT_EQ(view.level[0][0], 255);
  EXPECT_EQ(view.level[1][3], 128);  // round(0.5 * 255)
  EXPECT_EQ(view.level[0][1], 0);
}

TEST(GridTopView, AFineGridIsSummarisedInBlocks) {
  tracker::GridSpec grid;  // 1.1 x 0.5 x 0.3 m
  grid.step_m = 0.01;      // 110 x 50 x 30 cells: blocks of 3 x 3 columns
  std::vector<float> likelihood(static_cast<std::size_t>(grid.cell_count()), 0.0f);
  likelihood[static_cast<std::size_t>(grid.cell_index(109, 49, 29))] = 0.8f;
  GridTopView view;
  summarise_top_view(grid, likelihood, view);
  EXPECT_EQ(view.columns, 37);         // ceil(110 / 3)
  EXPECT_EQ(view.rows, 17);            // ceil(50 / 3)
  EXPECT_EQ(view.level[16][36], 204);  // round(0.8 * 255)
}

TEST(GridTopView, DrawnFarSideUp) {
  GridTopView view;
  view.columns = 3;
  view.rows = 2;
  view.level[0][0] = 255;  // worker's side, left: '@'
  view.level[1][2] = 1;    // far side, right: the faintest still shows '.'
  view.level[1][1] = 128;  // half: shade 5 of 9, '+'
  EXPECT_EQ(render_top_view(view),
            "top view, max likelihood over z (' ' none .. '@' 1); far side up\n"
            "+---+\n"
            "| +.|\n"
            "|@  |\n"
            "+---+\n"
            " worker's side; x ->\n");
  EXPECT_EQ(render_top_view(GridTopView{}), "grid: no frame pair tracked yet\n");
}

}  // namespace
}  // namespace handgrid::daemon
