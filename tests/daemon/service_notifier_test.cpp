// The sd_notify protocol against a datagram socket the test owns, as systemd's would be.
#include "daemon/systemd/service_notifier.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace {

using handgrid::daemon::ServiceNotifier;

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    std::filesystem::remove(path_);
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  }
  ~NotifySocket() {
    ::close(fd_);
    std::filesystem::remove(path_);
  }
  // The next datagram, or "" when none arrives within the deadline.
  std::string receive(int timeout_ms = 5000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) != 1) return "";
    char buffer[512];
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
  }

 private:
  std::string path_;
  int fd_ = -1;
};

std::string socket_path(const char* name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

TEST(ServiceNotifier, WithoutNotifySocketItIsSilent) {
  ::unsetenv("NOTIFY_SOCKET");
  ServiceNotifier notifier;
  EXPECT_FALSE(notifier.enabled());
  EXPECT_FALSE(notifier.send("READY=1"));
}

TEST(ServiceNotifier, SendsReadyStatusAndStoppingAsDatagrams) {
  const std::string path = socket_path("notify_ready.sock");
  NotifySocket systemd(path);
  ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ::unsetenv("WATCHDOG_USEC");
  ServiceNotifier notifier;
  ASSERT_TRUE(notifier.enabled());
  notifier.ready();
  notifier.status("running, 30.0 fps");
  notifier.stopping();
  EXPECT_EQ(systemd.receive(), "READY=1");
  EXPECT_EQ(systemd.receive(), "STATUS=running, 30.0 fps");
  EXPECT_EQ(systemd.receive(), "STOPPING=1");
  ::unsetenv("NOTIFY_SOCKET");
}

TEST(ServiceNotifier, FeedsTheWatchdogAtHalfItsPeriod) {
  const std::string path = socket_path("notify_watchdog.sock");
  NotifySocket systemd(path);
  ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  ServiceNotifier notifier;
  EXPECT_EQ(notifier.watchdog_usec(), 2'000'000);
  notifier.watchdog(10'000'000);  // first call: sent
  notifier.watchdog(10'500'000);  // 0.5 s later: too early
  notifier.watchdog(10'999'999);  // just under half the period: too early
  notifier.watchdog(11'000'000);  // half the period: sent
  EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
  EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
  EXPECT_EQ(systemd.receive(200), "");
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  ::unsetenv("WATCHDOG_PID");
}

TEST(ServiceNotifier, IgnoresAWatchdogMeantForAnotherProcess) {
  const std::string path = socket_path("notify_other.sock");
  NotifySocket systemd(path);
  ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid() + 1).c_str(), 1);
  ServiceNotifier notifier;
  EXPECT_EQ(notifier.watchdog_usec(), 0);
  notifier.watchdog(10'000'000);
  EXPECT_EQ(systemd.receive(200), "");
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  ::unsetenv("WATCHDOG_PID");
}

TEST(ServiceNotifier, AReceiverThatStopsReadingNeverBlocksTheSender) {
  const std::string path = socket_path("notify_full.sock");
  NotifySocket systemd(path);
  ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ServiceNotifier notifier;
  // Far more than a datagram queue holds (net.unix.max_dgram_qlen, 10 by default); a blocking
  // send would hang here for good.
  int delivered = 0;
  for (int i = 0; i < 1000; ++i) delivered += notifier.send("STATUS=" + std::to_string(i)) ? 1 : 0;
  EXPECT_LT(delivered, 1000);
  EXPECT_EQ(systemd.receive(), "STATUS=0");
  ::unsetenv("NOTIFY_SOCKET");
}

TEST(ServiceNotifier, ReachesAnAbstractSocket) {
  const std::string name = "handgrid-test-" + std::to_string(::getpid());
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path + 1, name.data(), name.size());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr),
                   static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size())),
            0);
  ::setenv("NOTIFY_SOCKET", ("@" + name).c_str(), 1);
  ServiceNotifier notifier;
  notifier.ready();
  pollfd p{fd, POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 5000), 1);
  char buffer[64];
  const ssize_t n = ::recv(fd, buffer, sizeof(buffer), 0);
  EXPECT_EQ(std::string(buffer, static_cast<std::size_t>(n > 0 ? n : 0)), "READY=1");
  ::close(fd);
  ::unsetenv("NOTIFY_SOCKET");
}

}  // namespace
