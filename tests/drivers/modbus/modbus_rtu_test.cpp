// The Modbus RTU slave on a socat pty pair against mbpoll and pymodbus: line settings, slave
// address filtering, reads and writes.
#include "drivers/modbus/modbus_server.hpp"

#include "known_state.hpp"
#include "peer_process.hpp"
#include "recording_sink.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace handgrid::drivers::modbus {
namespace {

using test::mbpoll_values;
using test::run_command;
using test::run_pymodbus;

class ModbusRtu : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("handgrid-modbus-rtu-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    slave_end_ = (dir_ / "slave").string();
    master_end_ = (dir_ / "master").string();
    socat_ = std::make_unique<test::BackgroundProcess>("socat pty,raw,echo=0,link=" + slave_end_ +
                                                       " pty,raw,echo=0,link=" + master_end_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!(std::filesystem::exists(slave_end_) && std::filesystem::exists(master_end_)) &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(std::filesystem::exists(master_end_)) << "socat made no pty pair";
  }
  void TearDown() override {
    if (server_) server_->stop();
    socat_.reset();
    std::filesystem::remove_all(dir_);
  }
  void start(Parity parity, bool allow_writes = true) {
    ServerOptions options;
    options.rtu.enabled = true;
    options.rtu.device = slave_end_;
    options.rtu.baud = 19200;
    options.rtu.parity = parity;
    options.rtu.stop_bits = 1;
    options.rtu.slave_id = 7;
    options.rtu.allow_writes = allow_writes;
    server_ = make_modbus_server(options, sink_);
    server_->publish(known_state());
    server_->start();
  }

  std::filesystem::path dir_;
  std::string slave_end_, master_end_;
  std::unique_ptr<test::BackgroundProcess> socat_;
  test::RecordingSink sink_;
  std::unique_ptr<ModbusServer> server_;
};

TEST_F(ModbusRtu, MbpollReadsInputRegistersWithoutParity) {
  start(Parity::none);
  const auto result = run_command(
      "mbpoll -m rtu -a 7 -b 19200 -P none -s 1 -t 3 -r 1 -c 10 -1 -o 2 " + master_end_);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto values = mbpoll_values(result.output);
  EXPECT_EQ(values.at(1), "49");    // 0x31: running, tracking, left valid
  EXPECT_EQ(values.at(2), "18");    // 0x12
  EXPECT_EQ(values.at(4), "4464");  // 0x1170
  EXPECT_EQ(values.at(5), "5994");
  EXPECT_EQ(values.at(10), "1");  // map version
}

TEST_F(ModbusRtu, MbpollReadsWithEvenParity) {
  start(Parity::even);
  const auto result = run_command(
      "mbpoll -m rtu -a 7 -b 19200 -P even -t 3:float -B -r 49 -c 1 -1 -o 2 " + master_end_);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(mbpoll_values(result.output).at(49), "0.8125");
}

// pyserial refuses parity on a pty (tcsetattr EINVAL), so pymodbus runs without.
TEST_F(ModbusRtu, PymodbusReadsAndWrites) {
  start(Parity::none);
  EXPECT_EQ(run_pymodbus("rtu " + master_end_ + " 19200 N 7 read-input 16 4").output,
            "3 813 65486 123");
  EXPECT_EQ(run_pymodbus("rtu " + master_end_ + " 19200 N 7 write 1 0").output, "ok");
  const auto commands = sink_.wait_for(1);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].kind, ControllerCommand::Kind::set_tracking);
  EXPECT_EQ(commands[0].value, 0u);
  EXPECT_EQ(run_pymodbus("rtu " + master_end_ + " 19200 N 7 read-input 60 1").output,
            "exception 2");
}

TEST_F(ModbusRtu, OtherSlaveAddressesGetNoAnswer) {
  start(Parity::none);
  const auto other =
      run_command("mbpoll -m rtu -a 8 -b 19200 -P none -t 3 -r 1 -c 1 -1 -o 0.5 " + master_end_);
  EXPECT_NE(other.exit_code, 0) << other.output;
  EXPECT_TRUE(mbpoll_values(other.output).empty()) << other.output;
  // The slave is still in step with the line afterwards.
  const auto own =
      run_command("mbpoll -m rtu -a 7 -b 19200 -P none -t 3 -r 10 -c 1 -1 -o 2 " + master_end_);
  EXPECT_EQ(mbpoll_values(own.output).at(10), "1") << own.output;
}

TEST_F(ModbusRtu, WritesAreRefusedWhenTheLineMayNotWrite) {
  start(Parity::none, false);
  EXPECT_EQ(run_pymodbus("rtu " + master_end_ + " 19200 N 7 write 0 5").output, "exception 1");
  EXPECT_TRUE(sink_.commands().empty());
}

TEST_F(ModbusRtu, Rs485ModeOnAPortWhoseDriverCannotIsReported) {
  ServerOptions options;
  options.rtu.enabled = true;
  options.rtu.device = slave_end_;
  options.rtu.rs485 = true;  // a pty has no RS-485 mode
  auto server = make_modbus_server(options, sink_);
  try {
    server->start();
    FAIL() << "started in RS-485 mode on a pty";
  } catch (const ModbusError& e) {
    EXPECT_NE(std::string(e.what()).find("does not support kernel RS-485 mode"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("outputs.modbus.rtu.rs485"), std::string::npos);
  }
}

TEST(ModbusRtuPort, AMissingDeviceIsReportedWithWhatToCheck) {
  test::RecordingSink sink;
  ServerOptions options;
  options.rtu.enabled = true;
  options.rtu.device = "/dev/handgrid-no-such-port";
  auto server = make_modbus_server(options, sink);
  try {
    server->start();
    FAIL() << "started on a missing port";
  } catch (const ModbusError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/handgrid-no-such-port"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("outputs.modbus.rtu.device"), std::string::npos);
  }
}

}  // namespace
}  // namespace handgrid::drivers::modbus
