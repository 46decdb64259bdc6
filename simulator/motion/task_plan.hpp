// The tower task as a sequence of takes (paper II-A): six cubes from the slide, and before each
// cube after the first the bolts of its joint, which the holes of the cube on top of the tower
// dictate. The board starts with the first cube's bolts, so cube 1 needs none.
#pragma once

#include "simulator/motion/random_source.hpp"
#include "simulator/motion/subject_style.hpp"

#include <vector>

namespace handgrid::sim {

enum class Hand { left, right };

enum class TakeKind { cube, bolt };

struct Step {
  Hand hand = Hand::right;
  TakeKind kind = TakeKind::cube;
  int cube = 0;  // 0-based: the cube taken, or for a bolt the cube whose top face receives it
  int bolt = 0;  // 0-based bolt within its joint (0 for cubes)
};

struct TowerPlan {
  // joint_bolts[k] is the hole count shared by the top of cube k and the bottom of cube k + 1, so
  // joint k takes that many bolts (cubes_per_tower − 1 joints).
  std::vector<int> joint_bolts;
  std::vector<Step> steps;
};

inline constexpr int kMinBoltsPerJoint = 1;
inline constexpr int kMaxBoltsPerJoint = 5;

// A fresh hole sequence each call; cubes always with the right hand, bolts with the left except
// with the subject's right_bolt_probability.
TowerPlan plan_tower(int cubes_per_tower, const SubjectStyle& style, RandomSource& random);

}  // namespace handgrid::sim
