// Request checks against the Modbus Application Protocol's rules, on hand-written PDUs.
#include "drivers/modbus/request_check.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace handgrid::drivers::modbus {
namespace {

Exception exception_of(std::vector<std::uint8_t> pdu, bool may_write = true) {
  return check_request(pdu, may_write).exception;
}

TEST(ModbusRequestCheck, ServesReadsWithinTheMap) {
  EXPECT_EQ(exception_of({0x04, 0x00, 0x00, 0x00, 60}), Exception::none);
  EXPECT_EQ(exception_of({0x04, 0x00, 59, 0x00, 1}), Exception::none);
  EXPECT_EQ(exception_of({0x03, 0x00, 0x00, 0x00, 4}), Exception::none);
  EXPECT_FALSE(check_request(std::vector<std::uint8_t>{0x04, 0, 0, 0, 1}, false).writes);
}

TEST(ModbusRequestCheck, AddressesPastTheMapAreIllegalAddresses) {
  EXPECT_EQ(exception_of({0x04, 0x00, 58, 0x00, 3}), Exception::illegal_data_address);
  EXPECT_EQ(exception_of({0x04, 0xFF, 0xFF, 0x00, 1}), Exception::illegal_data_address);
  EXPECT_EQ(exception_of({0x03, 0x00, 0x04, 0x00, 1}), Exception::illegal_data_address);
  EXPECT_EQ(exception_of({0x06, 0x00, 0x04, 0x00, 1}), Exception::illegal_data_address);
}

TEST(ModbusRequestCheck, QuantitiesOutsideTheProtocolLimitsAreIllegalValues) {
  EXPECT_EQ(exception_of({0x04, 0x00, 0x00, 0x00, 0}), Exception::illegal_data_value);
  // 126 registers: the quantity is checked before the address, so 03 and not 02.
  EXPECT_EQ(exception_of({0x04, 0x00, 0x00, 0x00, 126}), Exception::illegal_data_value);
  EXPECT_EQ(exception_of({0x10, 0x00, 0x00, 0x00, 124, 248}), Exception::illegal_data_value);
}

TEST(ModbusRequestCheck, MalformedPdusAreIllegalValues) {
  EXPECT_EQ(exception_of({0x04, 0x00, 0x00, 0x00}), Exception::illegal_data_value);
  EXPECT_EQ(exception_of({0x04, 0x00, 0x00, 0x00, 1, 0}), Exception::illegal_data_value);
  // Byte count 4 for 1 register, and a byte count that does not match the data sent.
  EXPECT_EQ(exception_of({0x10, 0x00, 0x00, 0x00, 1, 4, 0, 1, 0, 2}),
            Exception::illegal_data_value);
  EXPECT_EQ(exception_of({0x10, 0x00, 0x00, 0x00, 2, 4, 0, 1}), Exception::illegal_data_value);
  EXPECT_EQ(exception_of({0x06, 0x00, 0x00}), Exception::illegal_data_value);
}

TEST(ModbusRequestCheck, FunctionsOutsideTheMapAreIllegalFunctions) {
  EXPECT_EQ(exception_of({0x01, 0x00, 0x00, 0x00, 1}), Exception::illegal_function);  // coils
  EXPECT_EQ(exception_of({0x02, 0x00, 0x00, 0x00, 1}), Exception::illegal_function);
  EXPECT_EQ(exception_of({0x2B, 0x0E, 0x01, 0x00}), Exception::illegal_function);
  EXPECT_EQ(exception_of({0x84}), Exception::illegal_function);
}

TEST(ModbusRequestCheck, WritesFromAClientThatMayNotWriteAreRefusedFirst) {
  const std::vector<std::uint8_t> write_enable = {0x06, 0x00, 0x01, 0x00, 0x00};
  const CheckedRequest refused = check_request(write_enable, false);
  EXPECT_EQ(refused.exception, Exception::illegal_function);
  EXPECT_TRUE(refused.writes);
  EXPECT_TRUE(refused.commands.empty());
  // Even a write that would be malformed is refused as a write, not analysed.
  EXPECT_EQ(exception_of({0x10, 0x00, 0x09, 0x00, 1, 4}, false), Exception::illegal_function);
  EXPECT_EQ(exception_of({0x17, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0, 5}, false),
            Exception::illegal_function);
}

TEST(ModbusRequestCheck, WritesBecomeCommands) {
  const CheckedRequest single =
      check_request(std::vector<std::uint8_t>{0x06, 0x00, 0x03, 0x00, 0x02}, true);
  ASSERT_EQ(single.exception, Exception::none);
  ASSERT_EQ(single.commands.size(), 1u);
  EXPECT_EQ(single.commands[0].kind, ControllerCommand::Kind::select_task_model);
  EXPECT_EQ(single.commands[0].value, 2u);

  const CheckedRequest multiple = check_request(
      std::vector<std::uint8_t>{0x10, 0x00, 0x00, 0x00, 0x02, 0x04, 0x01, 0x02, 0x00, 0x01}, true);
  ASSERT_EQ(multiple.exception, Exception::none);
  ASSERT_EQ(multiple.commands.size(), 2u);
  EXPECT_EQ(multiple.commands[0].kind, ControllerCommand::Kind::heartbeat);
  EXPECT_EQ(multiple.commands[0].value, 0x0102u);
  EXPECT_EQ(multiple.commands[1].kind, ControllerCommand::Kind::set_tracking);
  EXPECT_EQ(multiple.commands[1].value, 1u);

  // Read/write multiple: read 4 from 0, write 1 (heartbeat 5) at 0.
  const CheckedRequest read_write =
      check_request(std::vector<std::uint8_t>{0x17, 0, 0, 0, 4, 0, 0, 0, 1, 2, 0, 5}, true);
  ASSERT_EQ(read_write.exception, Exception::none);
  ASSERT_EQ(read_write.commands.size(), 1u);
  EXPECT_EQ(read_write.commands[0].value, 5u);
  EXPECT_EQ(exception_of({0x17, 0, 0, 0, 5, 0, 0, 0, 1, 2, 0, 5}), Exception::illegal_data_address);
}

}  // namespace
}  // namespace handgrid::drivers::modbus
