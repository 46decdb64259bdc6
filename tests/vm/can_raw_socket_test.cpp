// Raw CAN sockets on the VM's vcan buses: the kernel interface the CAN output driver will use.
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "tests/vm/unique_fd.hpp"

namespace handgrid::vm {
namespace {

constexpr int kReplyTimeoutMs = 2000;

UniqueFd open_raw_can(const std::string& interface) {
  UniqueFd s(::socket(PF_CAN, SOCK_RAW, CAN_RAW));
  if (!s.valid()) return s;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(s.get(), SIOCGIFINDEX, &ifr) < 0) return UniqueFd();
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(s.get(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return UniqueFd();
  return s;
}

can_frame make_frame(canid_t id, std::initializer_list<unsigned char> data) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = static_cast<unsigned char>(data.size());
  std::copy(data.begin(), data.end(), f.data);
  return f;
}

bool send(const UniqueFd& s, const can_frame& f) {
  return ::write(s.get(), &f, sizeof f) == static_cast<ssize_t>(sizeof f);
}

bool receive(const UniqueFd& s, can_frame& f) {
  return wait_readable(s.get(), kReplyTimeoutMs) &&
         ::read(s.get(), &f, sizeof f) == static_cast<ssize_t>(sizeof f);
}

TEST(RawCanSocket, FrameSentOnVcan0ArrivesAtAnotherSocketOnIt) {
  UniqueFd sender = open_raw_can("vcan0");
  UniqueFd listener = open_raw_can("vcan0");
  ASSERT_TRUE(sender.valid() && listener.valid()) << "vcan0: " << std::strerror(errno);

  ASSERT_TRUE(send(sender, make_frame(0x181, {0x01, 0x02, 0xfe, 0xff})));
  can_frame got{};
  ASSERT_TRUE(receive(listener, got)) << "no frame within " << kReplyTimeoutMs << " ms";
  EXPECT_EQ(got.can_id, 0x181u);
  ASSERT_EQ(got.can_dlc, 4);
  EXPECT_EQ(got.data[0], 0x01);
  EXPECT_EQ(got.data[1], 0x02);
  EXPECT_EQ(got.data[2], 0xfe);
  EXPECT_EQ(got.data[3], 0xff);
}

TEST(RawCanSocket, FilterPassesOnlyTheSubscribedIdentifier) {
  UniqueFd sender = open_raw_can("vcan0");
  UniqueFd listener = open_raw_can("vcan0");
  ASSERT_TRUE(sender.valid() && listener.valid()) << "vcan0: " << std::strerror(errno);
  const can_filter only_0x201{0x201, CAN_SFF_MASK};
  ASSERT_EQ(
      ::setsockopt(listener.get(), SOL_CAN_RAW, CAN_RAW_FILTER, &only_0x201, sizeof only_0x201), 0);

  ASSERT_TRUE(send(sender, make_frame(0x202, {0xaa})));
  ASSERT_TRUE(send(sender, make_frame(0x201, {0x55})));
  can_frame got{};
  ASSERT_TRUE(receive(listener, got));
  EXPECT_EQ(got.can_id, 0x201u);
  EXPECT_EQ(got.data[0], 0x55);
  EXPECT_FALSE(wait_readable(listener.get(), 200)) << "a filtered-out frame came through";
}

TEST(RawCanSocket, BusesAreSeparate) {
  UniqueFd on_vcan1 = open_raw_can("vcan1");
  UniqueFd on_vcan0 = open_raw_can("vcan0");
  ASSERT_TRUE(on_vcan1.valid() && on_vcan0.valid()) << std::strerror(errno);

  ASSERT_TRUE(send(on_vcan1, make_frame(0x301, {0x07})));
  EXPECT_FALSE(wait_readable(on_vcan0.get(), 200)) << "a vcan1 frame reached vcan0";
}

}  // namespace
}  // namespace handgrid::vm
