// Drawing a tower's hole sequence and the order of its takes.
#include "simulator/motion/task_plan.hpp"

namespace handgrid::sim {

TowerPlan plan_tower(int cubes_per_tower, const SubjectStyle& style, RandomSource& random) {
  TowerPlan plan;
  for (int joint = 0; joint + 1 < cubes_per_tower; ++joint) {
    plan.joint_bolts.push_back(random.uniform_int(kMinBoltsPerJoint, kMaxBoltsPerJoint));
  }
  for (int cube = 0; cube < cubes_per_tower; ++cube) {
    if (cube > 0) {
      const int joint = cube - 1;
      for (int bolt = 0; bolt < plan.joint_bolts[joint]; ++bolt) {
        const Hand hand = random.chance(style.right_bolt_probability) ? Hand::right : Hand::left;
        plan.steps.push_back({hand, TakeKind::bolt, joint, bolt});
      }
    }
    plan.steps.push_back({Hand::right, TakeKind::cube, cube, 0});
  }
  return plan;
}

}  // namespace handgrid::sim
