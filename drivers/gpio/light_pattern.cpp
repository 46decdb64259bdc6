#include "drivers/gpio/light_pattern.hpp"

namespace handgrid::drivers {
namespace {

enum class Rhythm { dark, solid, slow, fast };

struct PatternRow {
  Rhythm rhythm;
  LampLevels stack;  // lamps lit in the on phase of a stack light
  LampLevels rgb;    // channels lit in the on phase of an RGB light
};

PatternRow row_for(LightPattern pattern) {
  switch (pattern) {
    case LightPattern::booting:
      return {Rhythm::slow, {.amber = true}, {.blue = true}};
    case LightPattern::both_hands:
      return {Rhythm::solid, {.green = true}, {.green = true}};
    case LightPattern::fewer_hands:
      return {Rhythm::slow, {.green = true}, {.green = true}};
    case LightPattern::degraded:
      return {Rhythm::solid, {.amber = true}, {.green = true, .red = true}};
    case LightPattern::fault_tracking:
      return {Rhythm::solid, {.red = true}, {.red = true}};
    case LightPattern::fault_output:
      return {Rhythm::slow, {.red = true}, {.red = true}};
    case LightPattern::fault_heartbeat:
      return {Rhythm::fast, {.red = true}, {.red = true}};
    case LightPattern::off:
      break;
  }
  return {Rhythm::dark, {}, {}};
}

bool in_on_half(std::int64_t since_ms, std::int64_t period_ms) {
  if (period_ms <= 0 || since_ms < 0) return true;
  return since_ms % period_ms < period_ms / 2;
}

}  // namespace

LightPattern pattern_for(const ApplianceState& state) {
  switch (state.health) {
    case Health::booting:
      return LightPattern::booting;
    case Health::running:
      return state.left.valid && state.right.valid ? LightPattern::both_hands
                                                   : LightPattern::fewer_hands;
    case Health::degraded:
      return LightPattern::degraded;
    case Health::fault:
      if (state.fault_bits & (fault_camera_lost | fault_tracking_stalled)) {
        return LightPattern::fault_tracking;
      }
      if (state.fault_bits & fault_output) return LightPattern::fault_output;
      if (state.fault_bits & fault_heartbeat_lost) return LightPattern::fault_heartbeat;
      return LightPattern::fault_tracking;
    case Health::stopping:
      break;
  }
  return LightPattern::off;
}

LampLevels lamp_levels(LightKind kind, LightPattern pattern, std::int64_t since_pattern_ms,
                       const BlinkPeriods& blink) {
  const PatternRow row = row_for(pattern);
  bool lit = false;
  switch (row.rhythm) {
    case Rhythm::dark:
      break;
    case Rhythm::solid:
      lit = true;
      break;
    case Rhythm::slow:
      lit = in_on_half(since_pattern_ms, blink.slow_ms);
      break;
    case Rhythm::fast:
      lit = in_on_half(since_pattern_ms, blink.fast_ms);
      break;
  }
  if (!lit) return {};
  return kind == LightKind::stack ? row.stack : row.rgb;
}

}  // namespace handgrid::drivers
