// The console's `grid`: the snapshot's coarse top view of the occupancy likelihood as ASCII.
#pragma once

#include "daemon/pipeline/pipeline_snapshot.hpp"

#include <string>

namespace handgrid::daemon {

// One character per block, from ' ' (nothing) through ".:-=+*#%" to '@' (likelihood 1), far
// side (highest y) at the top, the worker's side at the bottom, x growing to the right.
std::string render_top_view(const GridTopView& view);

}  // namespace handgrid::daemon
