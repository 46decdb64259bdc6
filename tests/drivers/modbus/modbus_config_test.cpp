// The outputs.modbus configuration keys: values reach the server options, mistakes are named.
#include "daemon/config/daemon_config.hpp"
#include "daemon/daemon_setup.hpp"
#include "tests/daemon/config_problems.hpp"

#include <gtest/gtest.h>

namespace handgrid::daemon {
namespace {

using test::problems_of;

TEST(ModbusConfig, ReadsEveryKey) {
  const DaemonConfig c = parse_config(
      "outputs:\n  modbus:\n"
      "    tcp: {enabled: true, address: 10.0.0.2, port: 1502, idle_timeout_s: 2.5,\n"
      "          max_clients: 3, write_allowlist: [10.0.0.0/24, 192.168.1.9]}\n"
      "    rtu: {enabled: true, device: /dev/ttyUSB0, baud: 9600, parity: none, stop_bits: 2,\n"
      "          slave_id: 17, rs485: true, allow_writes: false}\n"
      "    heartbeat_timeout_s: 0.5\n",
      "m.yaml");
  EXPECT_TRUE(c.modbus.tcp.enabled);
  EXPECT_EQ(c.modbus.tcp.address, "10.0.0.2");
  EXPECT_EQ(c.modbus.tcp.port, 1502);
  EXPECT_EQ(c.modbus.tcp.idle_timeout_us, 2'500'000);
  EXPECT_EQ(c.modbus.tcp.max_clients, 3);
  EXPECT_EQ(c.modbus.tcp.write_allowlist, (std::vector<std::string>{"10.0.0.0/24", "192.168.1.9"}));
  EXPECT_TRUE(c.modbus.rtu.enabled);
  EXPECT_EQ(c.modbus.rtu.device, "/dev/ttyUSB0");
  EXPECT_EQ(c.modbus.rtu.baud, 9600);
  EXPECT_EQ(c.modbus.rtu.parity, drivers::modbus::Parity::none);
  EXPECT_EQ(c.modbus.rtu.stop_bits, 2);
  EXPECT_EQ(c.modbus.rtu.slave_id, 17);
  EXPECT_TRUE(c.modbus.rtu.rs485);
  EXPECT_FALSE(c.modbus.rtu.allow_writes);
  EXPECT_EQ(c.modbus.heartbeat_timeout_us, 500'000);
}

TEST(ModbusConfig, DefaultsAreTheBoardsAndTheEmbeddedDefaultServesLoopback) {
  const DaemonConfig file = parse_config("", "empty.yaml");
  EXPECT_FALSE(file.modbus.tcp.enabled);
  EXPECT_EQ(file.modbus.tcp.port, 502);
  EXPECT_EQ(file.modbus.tcp.address, "0.0.0.0");
  EXPECT_TRUE(file.modbus.tcp.write_allowlist.empty());
  EXPECT_FALSE(file.modbus.rtu.enabled);
  EXPECT_EQ(file.modbus.rtu.parity, drivers::modbus::Parity::even);
  EXPECT_EQ(file.modbus.heartbeat_timeout_us, 2'000'000);

  // The build tree has no etc/handgrid/handgrid.yaml: the embedded default.
  const DaemonConfig embedded = resolve_config("");
  ASSERT_TRUE(embedded.source.empty());
  EXPECT_TRUE(embedded.modbus.tcp.enabled);
  EXPECT_EQ(embedded.modbus.tcp.address, "127.0.0.1");
  EXPECT_EQ(embedded.modbus.tcp.port, 1502);
  EXPECT_EQ(embedded.modbus.tcp.write_allowlist, std::vector<std::string>{"127.0.0.1"});
}

TEST(ModbusConfig, NamesBadValues) {
  const std::string message = problems_of(
      "outputs:\n  modbus:\n    tcp:\n"
      "      port: 70000\n"                              // line 4
      "      write_allowlist: [127.0.0.1, localhost]\n"  // line 5
      "    rtu:\n"
      "      parity: mark\n"   // line 7
      "      slave_id: 0\n");  // line 8
  EXPECT_NE(message.find("site/handgrid.yaml:4:13: outputs.modbus.tcp.port: 70000 is out of range"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:5:24: outputs.modbus.tcp.write_allowlist: entry 2 "
                         "'localhost' is not an IPv4 address or network"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:7:15: outputs.modbus.rtu.parity: 'mark' is not "
                         "allowed (expected one of none, even, odd)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("site/handgrid.yaml:8:17: outputs.modbus.rtu.slave_id: 0 is out of range"),
            std::string::npos)
      << message;
  EXPECT_NE(problems_of("outputs:\n  modbus:\n    tcp:\n      write_allowlist: 127.0.0.1\n")
                .find("not a list"),
            std::string::npos);
}

}  // namespace
}  // namespace handgrid::daemon
