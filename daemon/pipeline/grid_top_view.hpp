// The grid's likelihoods summarised into the snapshot's coarse top view (GridTopView). Pure,
// allocation-free: runs on the tracking loop after every pair.
#pragma once

#include "algorithms/tracker/grid_spec.hpp"
#include "daemon/pipeline/pipeline_snapshot.hpp"

#include <vector>

namespace handgrid::daemon {

// Cells are grouped into blocks of ceil(nx / kMaxColumns) x ceil(ny / kMaxRows) columns; each
// block shows its largest likelihood over all its cells and every z.
void summarise_top_view(const tracker::GridSpec& grid, const std::vector<float>& likelihood,
                        GridTopView& view);

}  // namespace handgrid::daemon
