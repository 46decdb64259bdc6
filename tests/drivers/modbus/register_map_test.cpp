// The register map against values worked out by hand.
#include "drivers/modbus/register_map.hpp"

#include "known_state.hpp"

#include <gtest/gtest.h>

namespace handgrid::drivers::modbus {
namespace {

using Kind = ControllerCommand::Kind;

TEST(ModbusRegisterMap, Float32IsHighWordFirst) {
  const auto words = float_registers(123456.0f);
  EXPECT_EQ(words[0], 0x47F1);
  EXPECT_EQ(words[1], 0x2000);
  const auto counter = uint32_registers(0x12345678u);
  EXPECT_EQ(counter[0], 0x1234);
  EXPECT_EQ(counter[1], 0x5678);
}

TEST(ModbusRegisterMap, EncodesEveryInputRegisterOfAKnownState) {
  const InputRegisters registers = encode_input_registers(known_state(), kKnownHeartbeatEcho);
  for (std::uint16_t address = 0; address < input::count; ++address) {
    const auto expected = known_input_registers().find(address);
    EXPECT_EQ(registers[address], expected == known_input_registers().end() ? 0 : expected->second)
        << "input register at PDU address " << address;
  }
}

TEST(ModbusRegisterMap, StatusWordCarriesHealthAndFlags) {
  ApplianceState state;
  state.health = Health::fault;
  state.tracking_enabled = false;
  state.right.valid = true;
  EXPECT_EQ(encode_input_registers(state, 0)[input::status_word], 0x0043);  // 3 | right valid
  state.health = Health::stopping;
  state.tracking_enabled = true;
  state.right.valid = false;
  EXPECT_EQ(encode_input_registers(state, 0)[input::status_word], 0x0014);
}

TEST(ModbusRegisterMap, HandFlagsSayValidDecidedAndOneCamera) {
  ApplianceState state;
  state.left.valid = true;
  state.left.one_camera = true;
  state.right.action_decided = true;
  const auto registers = encode_input_registers(state, 0);
  EXPECT_EQ(registers[16], 0x0005);  // left: valid (bit 0) | one camera (bit 2)
  EXPECT_EQ(registers[32], 0x0002);  // right: decided (bit 1) only
}

TEST(ModbusRegisterMap, PositionsSaturateInsteadOfWrapping) {
  ApplianceState state;
  state.left.position_m = {40.0, -33.0, -0.0004};
  const InputRegisters registers = encode_input_registers(state, 0);
  EXPECT_EQ(registers[input::left_hand + hand::position_mm], 0x7FFF);
  EXPECT_EQ(registers[input::left_hand + hand::position_mm + 1], 0x8000);
  EXPECT_EQ(registers[input::left_hand + hand::position_mm + 2], 0);
}

TEST(ModbusRegisterMap, HoldingRegistersReadBackTheEffectiveState) {
  ApplianceState state;
  state.tracking_enabled = false;
  state.task_model = 4;
  const HoldingRegisters registers = holding_registers_from(state, 513);
  EXPECT_EQ(registers[0], 513);
  EXPECT_EQ(registers[1], 0);
  EXPECT_EQ(registers[2], 0);
  EXPECT_EQ(registers[3], 4);
}

TEST(ModbusRegisterMap, DecodesAWriteOfEveryHoldingRegisterInOrder) {
  std::vector<ControllerCommand> commands;
  const std::uint16_t values[] = {9, 0, 1, 3};
  ASSERT_EQ(decode_holding_write(0, values, commands), Exception::none);
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[0].kind, Kind::heartbeat);
  EXPECT_EQ(commands[0].value, 9u);
  EXPECT_EQ(commands[1].kind, Kind::set_tracking);
  EXPECT_EQ(commands[1].value, 0u);
  EXPECT_EQ(commands[2].kind, Kind::reset_steps);
  EXPECT_EQ(commands[3].kind, Kind::select_task_model);
  EXPECT_EQ(commands[3].value, 3u);
}

TEST(ModbusRegisterMap, ResetZeroIsNoCommand) {
  std::vector<ControllerCommand> commands;
  const std::uint16_t values[] = {0};
  ASSERT_EQ(decode_holding_write(holding::reset_steps, values, commands), Exception::none);
  EXPECT_TRUE(commands.empty());
}

TEST(ModbusRegisterMap, RefusesBadValuesAndAddressesWithoutPartialCommands) {
  std::vector<ControllerCommand> commands;
  const std::uint16_t enable_two[] = {5, 2};
  EXPECT_EQ(decode_holding_write(0, enable_two, commands), Exception::illegal_data_value);
  const std::uint16_t reset_seven[] = {7};
  EXPECT_EQ(decode_holding_write(holding::reset_steps, reset_seven, commands),
            Exception::illegal_data_value);
  const std::uint16_t two[] = {1, 1};
  EXPECT_EQ(decode_holding_write(3, two, commands), Exception::illegal_data_address);
  EXPECT_EQ(decode_holding_write(4, std::span(two, 1), commands), Exception::illegal_data_address);
  EXPECT_TRUE(commands.empty());
}

}  // namespace
}  // namespace handgrid::drivers::modbus
