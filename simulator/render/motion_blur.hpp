// Worker states inside the exposure window, from the frame and the one before it.
#pragma once

#include "simulator/worker_frame.hpp"

#include <vector>

namespace handgrid::sim {

// The worker offset_s seconds from frame.t_us, linear in the motion since previous (negative
// offsets interpolate toward previous, positive ones extrapolate). Hands that appear or vanish
// between the two frames, and everything that is not a hand, stay as in frame.
WorkerFrame worker_at_offset(const WorkerFrame& frame, const WorkerFrame& previous,
                             double offset_s);

// Frame time first, then -exposure/2 and +exposure/2; only the frame itself without a usable
// previous frame or a positive exposure.
std::vector<WorkerFrame> exposure_samples(const WorkerFrame& frame, const WorkerFrame* previous,
                                          double exposure_s);

}  // namespace handgrid::sim
