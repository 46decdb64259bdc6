// What a hand does while it has nothing to do: it goes back to rest when the wait is long enough
// (the subject's return_to_rest_gap_s), otherwise hovers where it is; in both cases it drifts a
// little. Now and then a resting hand is pulled back off the desk, leaving the volume of interest
// toward the worker (y below the volume) for a second or two while staying visible (present).
#pragma once

#include "simulator/motion/hand_timeline.hpp"
#include "simulator/motion/motion_context.hpp"
#include "simulator/motion/task_plan.hpp"

namespace handgrid::sim {

// Extends the timeline with idle motion up to exactly until_s (nothing when it already ends
// later).
void fill_idle(const MotionContext& context, Hand hand, double until_s, HandTimeline& timeline);

// Where the hand will be at the end of fill_idle(until_s), as far as timing depends on it: rest
// when the wait sends it there, else where it is now.
cv::Vec3d idle_end_estimate_m(const MotionContext& context, Hand hand, double until_s,
                              const HandTimeline& timeline);

}  // namespace handgrid::sim
