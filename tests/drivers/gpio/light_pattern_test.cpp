// The status-light table against hand-written expectations: which pattern each state gets, and
// which lamps each pattern lights at instants inside its blink phases (slow 1000 ms, fast 250 ms).
#include "drivers/gpio/light_pattern.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace handgrid::drivers {
namespace {

constexpr BlinkPeriods kBlink{.slow_ms = 1000, .fast_ms = 250};

ApplianceState state(Health health, std::uint16_t fault_bits = 0, bool left = false,
                     bool right = false) {
  ApplianceState s;
  s.health = health;
  s.fault_bits = fault_bits;
  s.left.valid = left;
  s.right.valid = right;
  return s;
}

TEST(LightPattern, EachHealthAndHandCountGetsItsPattern) {
  EXPECT_EQ(pattern_for(state(Health::booting)), LightPattern::booting);
  EXPECT_EQ(pattern_for(state(Health::running, 0, true, true)), LightPattern::both_hands);
  EXPECT_EQ(pattern_for(state(Health::running, 0, true, false)), LightPattern::fewer_hands);
  EXPECT_EQ(pattern_for(state(Health::running, 0, false, true)), LightPattern::fewer_hands);
  EXPECT_EQ(pattern_for(state(Health::running, 0, false, false)), LightPattern::fewer_hands);
  EXPECT_EQ(pattern_for(state(Health::degraded, fault_camera_lost, true, true)),
            LightPattern::degraded);
  EXPECT_EQ(pattern_for(state(Health::stopping, 0, true, true)), LightPattern::off);
}

TEST(LightPattern, FaultShowsItsCause) {
  EXPECT_EQ(pattern_for(state(Health::fault, fault_camera_lost)), LightPattern::fault_tracking);
  EXPECT_EQ(pattern_for(state(Health::fault, fault_tracking_stalled)),
            LightPattern::fault_tracking);
  EXPECT_EQ(pattern_for(state(Health::fault, fault_output)), LightPattern::fault_output);
  EXPECT_EQ(pattern_for(state(Health::fault, fault_heartbeat_lost)), LightPattern::fault_heartbeat);
  // No cause, or one without a pattern of its own: the plain fault.
  EXPECT_EQ(pattern_for(state(Health::fault)), LightPattern::fault_tracking);
  EXPECT_EQ(pattern_for(state(Health::fault, fault_tracking_disabled)),
            LightPattern::fault_tracking);
}

TEST(LightPattern, SeveralFaultCausesShowTheOneToFixFirst) {
  EXPECT_EQ(
      pattern_for(state(Health::fault, fault_camera_lost | fault_output | fault_heartbeat_lost)),
      LightPattern::fault_tracking);
  EXPECT_EQ(pattern_for(state(Health::fault, fault_output | fault_heartbeat_lost)),
            LightPattern::fault_output);
  EXPECT_EQ(pattern_for(state(Health::fault, fault_heartbeat_lost | fault_config)),
            LightPattern::fault_heartbeat);
}

struct Expectation {
  LightPattern pattern;
  std::int64_t t_ms;
  LampLevels lit;
};

void expect_table(LightKind kind, const std::vector<Expectation>& table) {
  for (const auto& e : table) {
    const LampLevels got = lamp_levels(kind, e.pattern, e.t_ms, kBlink);
    EXPECT_EQ(got, e.lit) << "pattern " << static_cast<int>(e.pattern) << " at " << e.t_ms
                          << " ms: green " << got.green << " amber " << got.amber << " red "
                          << got.red << " blue " << got.blue;
  }
}

TEST(LightPattern, StackLightLampsAtTimesInsideTheBlinkPhases) {
  const LampLevels dark{}, green{.green = true}, amber{.amber = true}, red{.red = true};
  expect_table(LightKind::stack,
               {
                   {LightPattern::booting, 0, amber},
                   {LightPattern::booting, 100, amber},
                   {LightPattern::booting, 600, dark},
                   {LightPattern::booting, 1100, amber},
                   {LightPattern::booting, 1900, dark},
                   {LightPattern::both_hands, 0, green},
                   {LightPattern::both_hands, 600, green},
                   {LightPattern::both_hands, 1900, green},
                   {LightPattern::fewer_hands, 100, green},
                   {LightPattern::fewer_hands, 600, dark},
                   {LightPattern::fewer_hands, 2300, green},
                   {LightPattern::fewer_hands, 2700, dark},
                   {LightPattern::degraded, 100, amber},
                   {LightPattern::degraded, 600, amber},
                   {LightPattern::fault_tracking, 100, red},
                   {LightPattern::fault_tracking, 600, red},
                   {LightPattern::fault_output, 100, red},
                   {LightPattern::fault_output, 600, dark},
                   {LightPattern::fault_output, 1400, red},
                   {LightPattern::fault_heartbeat, 50, red},
                   {LightPattern::fault_heartbeat, 180, dark},
                   {LightPattern::fault_heartbeat, 300, red},
                   {LightPattern::fault_heartbeat, 430, dark},
                   {LightPattern::fault_heartbeat, 600, red},  // 2 x 250 + 100: on half
                   {LightPattern::off, 0, dark},
                   {LightPattern::off, 600, dark},
               });
}

TEST(LightPattern, RgbLightColoursAtTimesInsideTheBlinkPhases) {
  const LampLevels dark{}, green{.green = true}, red{.red = true}, blue{.blue = true};
  const LampLevels yellow{.green = true, .red = true};
  expect_table(LightKind::rgb, {
                                   {LightPattern::booting, 100, blue},
                                   {LightPattern::booting, 600, dark},
                                   {LightPattern::both_hands, 100, green},
                                   {LightPattern::both_hands, 600, green},
                                   {LightPattern::fewer_hands, 100, green},
                                   {LightPattern::fewer_hands, 600, dark},
                                   {LightPattern::degraded, 100, yellow},
                                   {LightPattern::degraded, 600, yellow},
                                   {LightPattern::fault_tracking, 600, red},
                                   {LightPattern::fault_output, 100, red},
                                   {LightPattern::fault_output, 600, dark},
                                   {LightPattern::fault_heartbeat, 50, red},
                                   {LightPattern::fault_heartbeat, 180, dark},
                                   {LightPattern::off, 100, dark},
                               });
}

TEST(LightPattern, BlinkPeriodsComeFromTheConfiguration) {
  const BlinkPeriods quick{.slow_ms = 400, .fast_ms = 100};
  const auto at = [&](LightPattern p, std::int64_t t_ms) {
    return lamp_levels(LightKind::stack, p, t_ms, quick).red;
  };
  EXPECT_TRUE(at(LightPattern::fault_output, 150));
  EXPECT_FALSE(at(LightPattern::fault_output, 250));
  EXPECT_TRUE(at(LightPattern::fault_output, 450));
  EXPECT_TRUE(at(LightPattern::fault_heartbeat, 30));
  EXPECT_FALSE(at(LightPattern::fault_heartbeat, 70));
  EXPECT_TRUE(at(LightPattern::fault_heartbeat, 130));
}

// A field engineer tells the states apart by eye: no two patterns may look the same over a
// slow period, on either kind of light.
TEST(LightPattern, NoTwoPatternsLookAlike) {
  const std::vector<LightPattern> all = {LightPattern::booting,         LightPattern::both_hands,
                                         LightPattern::fewer_hands,     LightPattern::degraded,
                                         LightPattern::fault_tracking,  LightPattern::fault_output,
                                         LightPattern::fault_heartbeat, LightPattern::off};
  for (const LightKind kind : {LightKind::stack, LightKind::rgb}) {
    std::set<std::vector<bool>> seen;
    for (const LightPattern pattern : all) {
      std::vector<bool> look;
      for (std::int64_t t_ms = 0; t_ms < 1000; t_ms += 25) {
        const LampLevels l = lamp_levels(kind, pattern, t_ms, kBlink);
        look.insert(look.end(), {l.green, l.amber, l.red, l.blue});
      }
      EXPECT_TRUE(seen.insert(look).second)
          << "pattern " << static_cast<int>(pattern) << " looks like another one";
    }
  }
}

}  // namespace
}  // namespace handgrid::drivers
