// The simulated hands move like hands: inside the workspace, without teleports, with bounded and
// continuous velocity and acceleration, grasping at the parts and assembling at the tower.
#include "simulator/motion/worker_motion.hpp"
#include "tests/simulator/motion/motion_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::sim::testing {
namespace {

constexpr int kSubjects = 20;
constexpr int kTowers = 2;

const HandState& hand_of(const WorkerFrame& frame, bool left) {
  return left ? frame.left : frame.right;
}
Action action_of(const WorkerFrame& frame, bool left) {
  return left ? frame.left_action : frame.right_action;
}

TEST(MotionKinematics, PalmsStayInTheVolumeExceptWhenPulledBackOffTheDesk) {
  const Box volume = WorkbenchLayout{}.volume;
  int frames_pulled_back = 0;
  for (int subject = 1; subject <= kSubjects; ++subject) {
    SubjectStyle style = sample_subject(21, subject);
    const SimulatedRun run = simulate_run(style, kTowers, subject);
    for (const WorkerFrame& frame : run.frames) {
      for (bool left : {true, false}) {
        const HandState& hand = hand_of(frame, left);
        ASSERT_TRUE(hand.present);
        ASSERT_GE(hand.palm_m[2], 0.02);
        ASSERT_LE(hand.palm_m[2], volume.max_m[2]);
        ASSERT_GE(hand.palm_m[0], volume.min_m[0]);
        ASSERT_LE(hand.palm_m[0], volume.max_m[0]);
        ASSERT_LE(hand.palm_m[1], volume.max_m[1]);
        if (hand.palm_m[1] < volume.min_m[1]) {
          // The only way out: back toward the worker, while idle.
          ASSERT_EQ(action_of(frame, left), Action::idle);
          ++frames_pulled_back;
        }
      }
    }
  }
  EXPECT_GT(frames_pulled_back, 0) << "no subject ever pulled a hand back off the desk";
}

TEST(MotionKinematics, NoTeleportsAndBoundedContinuousDerivatives) {
  const double dt = 1.0 / kTestFps;
  for (int subject = 1; subject <= kSubjects; ++subject) {
    const SimulatedRun run = simulate_run(sample_subject(22, subject), kTowers, subject);
    for (bool left : {true, false}) {
      for (std::size_t i = 3; i < run.frames.size(); ++i) {
        const cv::Vec3d p0 = hand_of(run.frames[i - 3], left).palm_m;
        const cv::Vec3d p1 = hand_of(run.frames[i - 2], left).palm_m;
        const cv::Vec3d p2 = hand_of(run.frames[i - 1], left).palm_m;
        const cv::Vec3d p3 = hand_of(run.frames[i], left).palm_m;
        ASSERT_LT(cv::norm(p3 - p2), 0.03) << "subject " << subject << " frame " << i;
        ASSERT_LT(cv::norm(p3 - p2) / dt, 1.8) << "speed, subject " << subject << " frame " << i;
        const double acceleration = cv::norm(p3 - 2.0 * p2 + p1) / (dt * dt);
        ASSERT_LT(acceleration, 25.0) << "subject " << subject << " frame " << i;
        // A jump in acceleration (a kink in velocity) would show as a huge third difference.
        const double jerk = cv::norm(p3 - 3.0 * p2 + 3.0 * p1 - p0) / (dt * dt * dt);
        ASSERT_LT(jerk, 1500.0) << "subject " << subject << " frame " << i;
      }
    }
  }
}

TEST(MotionKinematics, GraspsHappenAtThePartsAndAssemblyAtTheTower) {
  const WorkbenchLayout layout;
  for (int subject = 1; subject <= kSubjects; ++subject) {
    const SimulatedRun run = simulate_run(sample_subject(23, subject), kTowers, subject);
    for (const WorkerFrame& frame : run.frames) {
      for (bool left : {true, false}) {
        const cv::Vec3d p = hand_of(frame, left).palm_m;
        switch (action_of(frame, left)) {
          case Action::grasp_cube:
            ASSERT_TRUE(inside(layout.cube_vendor_zone, p)) << p;
            break;
          case Action::grasp_bolt:
            ASSERT_TRUE(inside(layout.bolt_box_zone, p)) << p;
            break;
          case Action::assemble:
            ASSERT_TRUE(inside(layout.tower_zone, p)) << p;
            break;
          default:
            break;
        }
      }
    }
  }
}

TEST(MotionKinematics, HandShapeFollowsTheTake) {
  const SimulatedRun run = simulate_run(sample_subject(24, 1), 1, 4);
  for (std::size_t i = 1; i < run.frames.size(); ++i) {
    const WorkerFrame& previous = run.frames[i - 1];
    const WorkerFrame& frame = run.frames[i];
    // The last frame of a grasp has the fingers closed, in a pinch for bolts and not for cubes.
    if (previous.right_action == Action::grasp_cube && frame.right_action != Action::grasp_cube) {
      EXPECT_GT(previous.right.grasp, 0.9);
      EXPECT_LT(previous.right.pinch, 0.1);
    }
    if (previous.left_action == Action::grasp_bolt && frame.left_action != Action::grasp_bolt) {
      EXPECT_GT(previous.left.grasp, 0.9);
      EXPECT_GT(previous.left.pinch, 0.9);
    }
    // Arriving at the part the hand is open (pre-shaped).
    if (previous.right_action == Action::reach_cube && frame.right_action == Action::grasp_cube) {
      EXPECT_LT(previous.right.grasp, 0.1);
    }
    ASSERT_LT(std::abs(frame.right.yaw_rad - previous.right.yaw_rad), 0.2);
    ASSERT_LT(std::abs(frame.left.grasp - previous.left.grasp), 0.2);
  }
}

}  // namespace
}  // namespace handgrid::sim::testing
