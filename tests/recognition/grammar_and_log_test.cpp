// The grammar's ordering rules, the action transitions it allows, step events and the assembly
// log built from them.
#include "algorithms/recognition/assembly_log.hpp"
#include "algorithms/recognition/composite_hmm.hpp"
#include "algorithms/recognition/recognition_scores.hpp"
#include "tests/recognition/recognition_test_models.hpp"

#include <gtest/gtest.h>

namespace {

using namespace handgrid;
using namespace handgrid::recognition;

TEST(Grammar, ChainsOnlyInOrder) {
  const HandGrammar g = test_models::tower_grammar().right;
  EXPECT_TRUE(g.allows(Action::reach_cube, Action::grasp_cube));
  EXPECT_TRUE(g.allows(Action::grasp_cube, Action::retract_cube));
  EXPECT_FALSE(g.allows(Action::reach_cube, Action::retract_cube));
  EXPECT_FALSE(g.allows(Action::reach_cube, Action::idle));
  EXPECT_FALSE(g.allows(Action::idle, Action::grasp_bolt));  // a chain is entered at its start
}

TEST(Grammar, UnitsInAnyOrder) {
  const HandGrammar g = test_models::tower_grammar().right;
  EXPECT_TRUE(g.allows(Action::retract_cube, Action::assemble));
  EXPECT_TRUE(g.allows(Action::retract_cube, Action::reach_bolt));
  EXPECT_TRUE(g.allows(Action::retract_cube, Action::reach_cube));
  EXPECT_TRUE(g.allows(Action::assemble, Action::idle));
  EXPECT_TRUE(g.allows(Action::idle, Action::reach_cube));
  EXPECT_FALSE(g.allows(Action::idle, Action::idle));
}

TEST(Grammar, LeftHandHasNoCubes) {
  const HandGrammar g = test_models::tower_grammar().left;
  EXPECT_FALSE(g.knows(Action::reach_cube));
  EXPECT_FALSE(g.allows(Action::idle, Action::reach_cube));
  EXPECT_TRUE(g.allows(Action::idle, Action::reach_bolt));
}

TEST(ActionTransitions, CountedWithOnePseudoCountPerAllowedPair) {
  const HandGrammar g = test_models::tower_grammar().left;
  CompositeHmm m;
  for (const Action a : g.actions) m.actions.push_back({a, {}, {}});
  // Segments idle, reach_bolt, grasp_bolt, retract_bolt, assemble (entries 0 1 2 3 4).
  estimate_action_transitions(m, g, {{0, 1, 2, 3, 4}});
  // idle may go to reach_bolt and assemble (retract_bolt and grasp_bolt are mid-chain): counts
  // 1 + 1 seen and 1 unseen, so 2/3 and 1/3.
  EXPECT_DOUBLE_EQ(m.action_transition(0, 1), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.action_transition(0, 4), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.action_transition(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(m.action_transition(1, 2), 1.0);  // reach -> grasp only
  // Initial: one pseudo-count per action plus the idle start: 2/6 for idle.
  EXPECT_DOUBLE_EQ(m.initial[0], 2.0 / 6.0);
}

TEST(ActionTransitions, AVariantTakesOverTheEntryFromItsPredecessor) {
  const HandGrammar g = test_models::tower_grammar().left;
  CompositeHmm m;
  for (const Action a : g.actions) m.actions.push_back({a, {}, {}});
  m.actions.push_back({Action::assemble, {}, Action::retract_bolt});  // entry 5
  EXPECT_TRUE(m.allows(g, 3, 5));
  EXPECT_FALSE(m.allows(g, 3, 4));  // the variant replaces retract_bolt -> assemble
  EXPECT_TRUE(m.allows(g, 0, 4));   // idle -> assemble still goes to the general model
  EXPECT_FALSE(m.allows(g, 0, 5));
  EXPECT_FALSE(m.may_start(5));
  estimate_action_transitions(m, g, {{0, 1, 2, 3, 5, 0}});
  // retract_bolt may go to idle, reach_bolt (a new take) and the variant: one pseudo-count each,
  // the variant seen once.
  EXPECT_DOUBLE_EQ(m.action_transition(3, 5), 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.action_transition(3, 0), 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.action_transition(3, 1), 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.action_transition(3, 4), 0.0);
  // The variant ends like assemble: to idle (seen) or reach_bolt: 2/3 and 1/3.
  EXPECT_DOUBLE_EQ(m.action_transition(5, 0), 2.0 / 3.0);
  // Only the five general models start: one pseudo-count each plus the idle start.
  EXPECT_DOUBLE_EQ(m.initial[0], 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.initial[5], 0.0);
}

TEST(StepEvents, OnePerRun) {
  using A = Action;
  const auto events = step_events({A::idle, A::idle, A::assemble, A::assemble, A::assemble});
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].action, A::idle);
  EXPECT_EQ(events[0].end_frame, 2);
  EXPECT_EQ(events[1].start_frame, 2);
  EXPECT_EQ(events[1].end_frame, 5);
}

TEST(AssemblyLog, TakesBecomeStepsAndCubesRaiseTheTower) {
  AssemblyLog log(60.0);
  using A = Action;
  // Right hand: a full cube take (frames 60..150), then an aborted reach, then assembling.
  log.add(HandSide::right, {A::idle, 0, 60});
  log.add(HandSide::right, {A::reach_cube, 60, 90});
  log.add(HandSide::right, {A::grasp_cube, 90, 120});
  log.add(HandSide::right, {A::retract_cube, 120, 150});
  log.add(HandSide::right, {A::assemble, 150, 240});
  log.add(HandSide::right, {A::reach_cube, 240, 270});
  log.add(HandSide::right, {A::idle, 270, 300});
  // Left hand: one bolt.
  log.add(HandSide::left, {A::reach_bolt, 0, 30});
  log.add(HandSide::left, {A::grasp_bolt, 30, 60});
  log.add(HandSide::left, {A::retract_bolt, 60, 90});
  log.close();
  const auto& steps = log.steps();
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].movement, GeneralMovement::take_cube);
  EXPECT_DOUBLE_EQ(steps[0].start_s, 1.0);
  EXPECT_DOUBLE_EQ(steps[0].end_s, 2.5);
  EXPECT_DOUBLE_EQ(steps[0].duration_s(), 1.5);
  EXPECT_EQ(steps[0].tower_level, 1);
  EXPECT_EQ(steps[1].movement, GeneralMovement::assemble);
  EXPECT_DOUBLE_EQ(steps[1].duration_s(), 1.5);
  EXPECT_EQ(steps[2].hand, HandSide::left);
  EXPECT_EQ(steps[2].movement, GeneralMovement::take_bolt);
  EXPECT_EQ(log.tower_level(), 1);
}

TEST(RecognitionScores, GeneralMovementForgivesSubActions) {
  using A = Action;
  RecognitionScores s;
  s.add({A::reach_cube, A::grasp_cube, A::idle, A::assemble},
        {A::grasp_cube, A::grasp_cube, A::assemble, A::assemble});
  EXPECT_DOUBLE_EQ(s.strict_accuracy(), 0.5);
  EXPECT_DOUBLE_EQ(s.general_movement_accuracy(), 0.75);
  EXPECT_EQ(s.counts[static_cast<int>(A::idle)][static_cast<int>(A::assemble)], 1);
}

}  // namespace
