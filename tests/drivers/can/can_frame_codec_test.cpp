// The CAN frames against bytes worked out by hand from config/handgrid.dbc's layout.
#include "drivers/can/can_frame_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace handgrid::drivers {
namespace {

std::vector<std::uint8_t> bytes(const CanFrame& frame) {
  return {frame.data.begin(), frame.data.begin() + frame.size};
}

CanFrame frame(std::uint32_t id, std::vector<std::uint8_t> data) {
  CanFrame f;
  f.id = id;
  f.size = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data.begin());
  return f;
}

ApplianceState example_state() {
  ApplianceState s;
  s.health = Health::degraded;
  s.fault_bits = fault_camera_degraded | fault_output;  // 0x0012
  s.tracking_enabled = true;
  s.frame_counter = 0x00012345;
  s.frame_rate_hz = 59.94;
  s.task_model = 3;
  s.left.valid = true;
  s.left.position_m = {0.1234, -0.0456, 1.5};
  s.left.velocity_m_s = {-40.0, 0.25, 0.0};
  s.right.valid = false;
  s.right.position_m = {0.5, 0.0, 0.02};
  s.right.velocity_m_s = {-2.5, 0.0004, 40.0};
  s.right.action_decided = true;
  s.right.action = Action::grasp_bolt;
  s.right.action_confidence = 0.876;
  s.right.last_step = Action::reach_bolt;
  s.right.steps_completed = 0x01020304;
  return s;
}

TEST(CanFrameCodec, StatusCarriesHealthFlagsFaultsCounterRateAndModel) {
  // health 2; flags: tracking 0x01 | left valid 0x02 | alive 0xB << 4; faults 0x0012 LE;
  // frame counter 0x2345 LE; 59.94 Hz / 0.5 = 119.88 -> 120 = 0x78; model 3.
  const CanFrame f = encode_status(example_state(), 0x1B, kDefaultCanIdBase);
  EXPECT_EQ(f.id, 0x100u);
  EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0x02, 0xB3, 0x12, 0x00, 0x45, 0x23, 0x78, 0x03}));
}

TEST(CanFrameCodec, StatusSaturatesRateAndModel) {
  ApplianceState s;
  s.frame_rate_hz = 300;
  s.task_model = 1000;
  s.tracking_enabled = false;
  const CanFrame f = encode_status(s, 0, kDefaultCanIdBase);
  EXPECT_EQ(f.data[0], 0x00);  // booting
  EXPECT_EQ(f.data[1], 0x00);
  EXPECT_EQ(f.data[6], 0xFF);
  EXPECT_EQ(f.data[7], 0xFF);
}

TEST(CanFrameCodec, OneCameraIsBit49OfPositionAndVelocity) {
  ApplianceState s;
  s.left.valid = true;
  s.left.one_camera = true;
  EXPECT_EQ(encode_position(s, HandSide::left, kDefaultCanIdBase).data[6], 0x03);
  EXPECT_EQ(encode_velocity(s, HandSide::left, kDefaultCanIdBase).data[6], 0x03);
  EXPECT_EQ(encode_position(s, HandSide::right, kDefaultCanIdBase).data[6], 0x00);
}

TEST(CanFrameCodec, PositionIsMillimetresLittleEndianWithValidAndCounter) {
  // 123 = 0x007B, -46 = 0xFFD2 (-45.6 rounds away), 1500 = 0x05DC, valid, counter low byte 0x45.
  const CanFrame f = encode_position(example_state(), HandSide::left, kDefaultCanIdBase);
  EXPECT_EQ(f.id, 0x101u);
  EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0x7B, 0x00, 0xD2, 0xFF, 0xDC, 0x05, 0x01, 0x45}));
}

TEST(CanFrameCodec, RightPositionOfAnUntrackedHandIsMarkedInvalid) {
  // 500 = 0x01F4, 0, 20 = 0x0014; not valid.
  const CanFrame f = encode_position(example_state(), HandSide::right, kDefaultCanIdBase);
  EXPECT_EQ(f.id, 0x102u);
  EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0xF4, 0x01, 0x00, 0x00, 0x14, 0x00, 0x00, 0x45}));
}

TEST(CanFrameCodec, VelocitySaturatesAtTheSigned16BitRange) {
  // left: -40 m/s -> -32768 = 0x8000, 250 = 0x00FA, 0.
  const CanFrame left = encode_velocity(example_state(), HandSide::left, kDefaultCanIdBase);
  EXPECT_EQ(left.id, 0x103u);
  EXPECT_EQ(bytes(left),
            (std::vector<std::uint8_t>{0x00, 0x80, 0xFA, 0x00, 0x00, 0x00, 0x01, 0x45}));
  // right: -2500 = 0xF63C, 0.4 -> 0, 40 m/s -> 32767 = 0x7FFF.
  const CanFrame right = encode_velocity(example_state(), HandSide::right, kDefaultCanIdBase);
  EXPECT_EQ(right.id, 0x104u);
  EXPECT_EQ(bytes(right),
            (std::vector<std::uint8_t>{0x3C, 0xF6, 0x00, 0x00, 0xFF, 0x7F, 0x00, 0x45}));
}

TEST(CanFrameCodec, NotANumberPositionIsSentAsZero) {
  ApplianceState s;
  s.left.position_m = {std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity(), -0.001};
  const CanFrame f = encode_position(s, HandSide::left, kDefaultCanIdBase);
  EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0x00, 0x00, 0xFF, 0x7F, 0xFF, 0xFF, 0x00, 0x00}));
}

TEST(CanFrameCodec, ActionCarriesActionDecidedConfidenceLastStepAndSteps) {
  // grasp_bolt 5, decided, 87.6 % -> 88 = 0x58, reach_bolt 4, 0x01020304 LE.
  const CanFrame right = encode_action(example_state(), HandSide::right, kDefaultCanIdBase);
  EXPECT_EQ(right.id, 0x106u);
  EXPECT_EQ(bytes(right),
            (std::vector<std::uint8_t>{0x05, 0x01, 0x58, 0x04, 0x04, 0x03, 0x02, 0x01}));
  const CanFrame left = encode_action(example_state(), HandSide::left, kDefaultCanIdBase);
  EXPECT_EQ(left.id, 0x105u);
  EXPECT_EQ(bytes(left), (std::vector<std::uint8_t>(8, 0x00)));
}

TEST(CanFrameCodec, IdentifiersFollowTheBase) {
  const ApplianceState s = example_state();
  EXPECT_EQ(encode_status(s, 0, 0x300).id, 0x300u);
  EXPECT_EQ(encode_position(s, HandSide::right, 0x300).id, 0x302u);
  EXPECT_EQ(encode_velocity(s, HandSide::left, 0x300).id, 0x303u);
  EXPECT_EQ(encode_action(s, HandSide::right, 0x300).id, 0x306u);
  EXPECT_EQ(encode_status(s, 0, kHighestCanIdBase).id, 0x7ECu);
  // The payload does not depend on the base.
  EXPECT_EQ(bytes(encode_position(s, HandSide::left, 0x300)),
            bytes(encode_position(s, HandSide::left, kDefaultCanIdBase)));
}

TEST(CanFrameCodec, TrackingCommandUsesBitZero) {
  using Kind = ControllerCommand::Kind;
  DecodedCommand d = decode_command(frame(0x110, {0x01}), kDefaultCanIdBase);
  ASSERT_EQ(d.result, CommandDecoding::command);
  EXPECT_EQ(d.command.kind, Kind::set_tracking);
  EXPECT_EQ(d.command.value, 1u);
  d = decode_command(frame(0x110, {0xFE}), kDefaultCanIdBase);
  ASSERT_EQ(d.result, CommandDecoding::command);
  EXPECT_EQ(d.command.value, 0u);
}

TEST(CanFrameCodec, ResetStepsOnlyWhenTheBitIsSet) {
  DecodedCommand d = decode_command(frame(0x111, {0x01}), kDefaultCanIdBase);
  ASSERT_EQ(d.result, CommandDecoding::command);
  EXPECT_EQ(d.command.kind, ControllerCommand::Kind::reset_steps);
  EXPECT_EQ(decode_command(frame(0x111, {0x00}), kDefaultCanIdBase).result, CommandDecoding::no_op);
}

TEST(CanFrameCodec, SelectModelAndHeartbeatCarryTheirValues) {
  DecodedCommand d = decode_command(frame(0x112, {0x07}), kDefaultCanIdBase);
  ASSERT_EQ(d.result, CommandDecoding::command);
  EXPECT_EQ(d.command.kind, ControllerCommand::Kind::select_task_model);
  EXPECT_EQ(d.command.value, 7u);
  // 0x34 0x12 little-endian is 0x1234; bytes past the DBC's length are ignored.
  d = decode_command(frame(0x113, {0x34, 0x12, 0xAA, 0xBB}), kDefaultCanIdBase);
  ASSERT_EQ(d.result, CommandDecoding::command);
  EXPECT_EQ(d.command.kind, ControllerCommand::Kind::heartbeat);
  EXPECT_EQ(d.command.value, 0x1234u);
}

TEST(CanFrameCodec, ShortCommandFramesAreRejected) {
  EXPECT_EQ(decode_command(frame(0x113, {0x34}), kDefaultCanIdBase).result,
            CommandDecoding::too_short);
  EXPECT_EQ(decode_command(frame(0x110, {}), kDefaultCanIdBase).result, CommandDecoding::too_short);
}

TEST(CanFrameCodec, OtherIdentifiersAreNotCommands) {
  for (const std::uint32_t id : {0x0FFu, 0x100u, 0x101u, 0x10Fu, 0x114u, 0x210u}) {
    EXPECT_EQ(decode_command(frame(id, {0x01, 0x00}), kDefaultCanIdBase).result,
              CommandDecoding::not_a_command)
        << std::hex << id;
  }
  // With base 0x300 the tracking command is 0x310, and 0x110 is someone else's.
  EXPECT_EQ(decode_command(frame(0x110, {0x01}), 0x300).result, CommandDecoding::not_a_command);
  EXPECT_EQ(decode_command(frame(0x310, {0x01}), 0x300).result, CommandDecoding::command);
}

}  // namespace
}  // namespace handgrid::drivers
