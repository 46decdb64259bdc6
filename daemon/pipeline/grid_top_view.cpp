#include "daemon/pipeline/grid_top_view.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::daemon {

void summarise_top_view(const tracker::GridSpec& grid, const std::vector<float>& likelihood,
                        GridTopView& view) {
  const cv::Vec3i cells = grid.cells_per_axis();
  if (cells[0] <= 0 || cells[1] <= 0 ||
      likelihood.size() < static_cast<std::size_t>(grid.cell_count())) {
    view.columns = view.rows = 0;
    return;
  }
  const int block_x = (cells[0] + GridTopView::kMaxColumns - 1) / GridTopView::kMaxColumns;
  const int block_y = (cells[1] + GridTopView::kMaxRows - 1) / GridTopView::kMaxRows;
  view.columns = static_cast<std::uint8_t>((cells[0] + block_x - 1) / block_x);
  view.rows = static_cast<std::uint8_t>((cells[1] + block_y - 1) / block_y);
  float peak[GridTopView::kMaxRows][GridTopView::kMaxColumns] = {};
  for (int iz = 0; iz < cells[2]; ++iz) {
    for (int iy = 0; iy < cells[1]; ++iy) {
      for (int ix = 0; ix < cells[0]; ++ix) {
        float& block = peak[iy / block_y][ix / block_x];
        block = std::max(block, likelihood[static_cast<std::size_t>(grid.cell_index(ix, iy, iz))]);
      }
    }
  }
  for (int row = 0; row < view.rows; ++row) {
    for (int column = 0; column < view.columns; ++column) {
      const float p = std::clamp(peak[row][column], 0.0f, 1.0f);
      view.level[row][column] = static_cast<std::uint8_t>(std::lround(p * 255.0f));
    }
  }
}

}  // namespace handgrid::daemon
