// The write allowlist's parsing and matching, and the heartbeat monitor's timing.
#include "drivers/modbus/client_allowlist.hpp"
#include "drivers/modbus/heartbeat_monitor.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace handgrid::drivers::modbus {
namespace {

constexpr std::uint32_t ip(unsigned a, unsigned b, unsigned c, unsigned d) {
  return (a << 24) | (b << 16) | (c << 8) | d;
}

TEST(ModbusClientAllowlist, MatchesAddressesAndNetworks) {
  const ClientAllowlist allowlist({"192.168.1.0/24", "10.0.0.5"});
  EXPECT_TRUE(allowlist.allows(ip(192, 168, 1, 77)));
  EXPECT_TRUE(allowlist.allows(ip(192, 168, 1, 0)));
  EXPECT_FALSE(allowlist.allows(ip(192, 168, 2, 1)));
  EXPECT_TRUE(allowlist.allows(ip(10, 0, 0, 5)));
  EXPECT_FALSE(allowlist.allows(ip(10, 0, 0, 6)));
  EXPECT_TRUE(ClientAllowlist({"0.0.0.0/0"}).allows(ip(8, 8, 8, 8)));
  // Host bits in a network entry are ignored: 10.1.2.3/8 is 10.0.0.0/8.
  EXPECT_TRUE(ClientAllowlist({"10.1.2.3/8"}).allows(ip(10, 200, 0, 1)));
}

TEST(ModbusClientAllowlist, AnEmptyListLetsNobodyWrite) {
  EXPECT_FALSE(ClientAllowlist().allows(ip(127, 0, 0, 1)));
}

TEST(ModbusClientAllowlist, RejectsEntriesThatAreNotAddresses) {
  for (const char* bad : {"256.1.1.1", "1.2.3", "1.2.3.4/33", "1.2.3.4 ", "a.b.c.d", "1.2.3.4/", "",
                          "1..2.3", "1.2.3.4.5", "0001.2.3.4"}) {
    EXPECT_FALSE(parse_allow_rule(bad).has_value()) << bad;
  }
  EXPECT_THROW(ClientAllowlist({"127.0.0.1", "localhost"}), std::invalid_argument);
}

TEST(ModbusHeartbeatMonitor, IsLostOnlyAfterAFirstBeatAndTheTimeout) {
  HeartbeatMonitor monitor(2'000'000);
  EXPECT_FALSE(monitor.lost(100'000'000));  // never beaten: not monitored yet
  monitor.beat(1'000'000, 41);
  EXPECT_EQ(monitor.last_value(), 41);
  EXPECT_FALSE(monitor.lost(3'000'000));
  EXPECT_TRUE(monitor.lost(3'000'001));
  monitor.beat(3'500'000, 42);
  EXPECT_FALSE(monitor.lost(5'000'000));
}

TEST(ModbusHeartbeatMonitor, ZeroTimeoutNeverLoses) {
  HeartbeatMonitor monitor(0);
  monitor.beat(0, 1);
  EXPECT_FALSE(monitor.lost(1'000'000'000));
}

}  // namespace
}  // namespace handgrid::drivers::modbus
