// The grammar checker itself: it must accept a well-formed tower and catch each kind of break.
#include "tests/simulator/motion/task_grammar_checker.hpp"

#include <gtest/gtest.h>

namespace handgrid::sim::testing {
namespace {

using A = Action;

void append(std::vector<A>& labels, A action, int frames) {
  labels.insert(labels.end(), frames, action);
}

void take(std::vector<A>& hand, std::vector<A>& other, bool cube) {
  const int before = static_cast<int>(hand.size());
  append(hand, cube ? A::reach_cube : A::reach_bolt, 3);
  append(hand, cube ? A::grasp_cube : A::grasp_bolt, 2);
  append(hand, cube ? A::retract_cube : A::retract_bolt, 3);
  append(hand, A::assemble, 2);
  append(hand, A::idle, 1);
  append(other, A::idle, static_cast<int>(hand.size()) - before);
}

struct Labels {
  std::vector<A> left{A::idle};
  std::vector<A> right{A::idle};
};

Labels tower(const std::vector<int>& bolts) {
  Labels labels;
  take(labels.right, labels.left, true);
  for (int joint_bolts : bolts) {
    for (int b = 0; b < joint_bolts; ++b) take(labels.left, labels.right, false);
    take(labels.right, labels.left, true);
  }
  return labels;
}

TEST(MotionGrammarChecker, AcceptsAWellFormedTower) {
  const Labels labels = tower({1, 5, 2, 3, 4});
  const GrammarReport report = check_task_grammar(labels.left, labels.right);
  EXPECT_TRUE(report.violations.empty()) << report.violations.front();
  EXPECT_EQ(report.towers, 1);
  EXPECT_EQ(report.bolts_per_joint, (std::vector<int>{1, 5, 2, 3, 4}));
}

TEST(MotionGrammarChecker, RejectsAJointWithoutBoltsOrWithSix) {
  EXPECT_FALSE(check_task_grammar(tower({1, 0, 2, 3, 4}).left, tower({1, 0, 2, 3, 4}).right)
                   .violations.empty());
  EXPECT_FALSE(check_task_grammar(tower({1, 6, 2, 3, 4}).left, tower({1, 6, 2, 3, 4}).right)
                   .violations.empty());
}

TEST(MotionGrammarChecker, RejectsAnIncompleteTower) {
  EXPECT_FALSE(
      check_task_grammar(tower({1, 2, 3}).left, tower({1, 2, 3}).right).violations.empty());
}

TEST(MotionGrammarChecker, RejectsSubActionsOutOfOrder) {
  Labels labels = tower({1, 1, 1, 1, 1});
  // A reach straight into a retract, skipping the grasp.
  const auto grasp = std::find(labels.right.begin(), labels.right.end(), A::grasp_cube);
  std::fill(grasp, grasp + 2, A::reach_cube);
  EXPECT_FALSE(check_task_grammar(labels.left, labels.right).violations.empty());
}

TEST(MotionGrammarChecker, RejectsCubeActionsOfTheLeftHand) {
  Labels labels = tower({1, 1, 1, 1, 1});
  std::swap(labels.left, labels.right);
  const GrammarReport report = check_task_grammar(labels.left, labels.right);
  EXPECT_FALSE(report.violations.empty());
}

}  // namespace
}  // namespace handgrid::sim::testing
