// What every piece of the motion planner reads: the desk, the subject and the random stream.
#pragma once

#include "simulator/motion/random_source.hpp"
#include "simulator/motion/subject_style.hpp"
#include "simulator/workbench_layout.hpp"

namespace handgrid::sim {

struct MotionContext {
  const WorkbenchLayout& layout;
  const SubjectStyle& style;
  RandomSource& random;
};

}  // namespace handgrid::sim
