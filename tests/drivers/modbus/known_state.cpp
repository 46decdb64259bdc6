// The values come from the map in docs/modbus.md, computed by hand (floats with their IEEE 754
// bit patterns), never by the encoder.
#include "known_state.hpp"

namespace handgrid::drivers::modbus {

ApplianceState known_state() {
  ApplianceState s;
  s.health = Health::running;
  s.fault_bits = fault_camera_degraded | fault_output;
  s.tracking_enabled = true;
  s.frame_counter = 70000;
  s.frame_rate_hz = 59.94;
  s.t_us = 5'000'123'456;
  s.task_model = 2;
  s.left.valid = true;
  s.left.position_m = {0.8125, -0.05, 0.1234};
  s.left.velocity_m_s = {0.25, -40.0, 0.0};  // -40 m/s saturates
  s.left.action_decided = true;
  s.left.action = Action::grasp_cube;
  s.left.action_confidence = 0.8766;
  s.left.steps_completed = 65537;
  s.left.last_step = Action::reach_cube;
  s.right.valid = false;
  s.right.position_m = {0.45, 0.2, 0.05};
  s.right.action_decided = false;
  s.right.action_confidence = 1.7;  // clamped to 1000 per mille
  s.right.steps_completed = 3;
  s.right.last_step = Action::assemble;
  return s;
}

const std::map<std::uint16_t, std::uint16_t>& known_input_registers() {
  static const std::map<std::uint16_t, std::uint16_t> registers = {
      {0, 0x0031},  // running (1) | tracking enabled (0x10) | left valid (0x20)
      {1, 0x0012},  // camera degraded (0x02) | output (0x10)
      {2, 0x0001},
      {3, 0x1170},  // 70000 = 0x00011170
      {4, 5994},    // 59.94 Hz in 0.01 Hz
      {5, 2},
      {6, 0x004C},
      {7, 0x4BBB},  // 5000123 ms = 0x004C4BBB
      {8, 77},
      {9, 1},
      // Left hand block at 16.
      {16, 0x0003},  // valid | decided
      {17, 813},     // 812.5 mm rounds away from zero
      {18, 0xFFCE},  // -50 mm
      {19, 123},     // 123.4 mm
      {20, 250},
      {21, 0x8000},  // -40000 mm/s saturates at -32768
      {23, 2},       // grasp_cube
      {24, 877},     // 0.8766
      {25, 0x0001},
      {26, 0x0001},  // 65537 steps
      {27, 1},       // reach_cube
      // Right hand block at 32: not valid, not decided.
      {33, 450},
      {34, 200},
      {35, 50},
      {40, 1000},
      {42, 3},
      {43, 7},  // assemble
      // Positions as float32 metres, high word first.
      {48, 0x3F50},
      {49, 0x0000},  // 0.8125
      {50, 0xBD4C},
      {51, 0xCCCD},  // -0.05
      {52, 0x3DFC},
      {53, 0xB924},  // 0.1234
      {54, 0x3EE6},
      {55, 0x6666},  // 0.45
      {56, 0x3E4C},
      {57, 0xCCCD},  // 0.2
      {58, 0x3D4C},
      {59, 0xCCCD},  // 0.05
  };
  return registers;
}

}  // namespace handgrid::drivers::modbus
