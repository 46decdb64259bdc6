// The systemd unit as systemd itself reads it (`systemd-analyze verify`), and the settings the
// appliance depends on: notify + watchdog, the service user, the capability for port 502, and
// the sandbox letting through exactly the device and socket kinds handgridd drives.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string unit_text() {
  std::ifstream in(fs::path(HANDGRID_SOURCE_DIR) / "systemd/handgridd.service");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool has_line(const std::string& text, const std::string& line) {
  return ("\n" + text).find("\n" + line + "\n") != std::string::npos;
}

TEST(SystemdUnit, SystemdAnalyzeVerifyPasses) {
  // systemd-analyze checks that ExecStart's program exists: point it at this build's daemon.
  std::string text = unit_text();
  const std::string installed = "/usr/bin/handgridd";
  const std::string built = (fs::path(HANDGRID_BUILD_DIR) / "bin/handgridd").string();
  for (std::size_t at = text.find(installed); at != std::string::npos;
       at = text.find(installed, at + built.size())) {
    text.replace(at, installed.size(), built);
  }
  const fs::path dir = fs::path(::testing::TempDir()) / "systemd_unit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "handgridd.service") << text;

  FILE* pipe =
      popen(("systemd-analyze verify --man=no '" + (dir / "handgridd.service").string() + "' 2>&1")
                .c_str(),
            "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_EQ(output, "");
}

TEST(SystemdUnit, NotifiesReadinessAndFeedsAWatchdog) {
  const std::string text = unit_text();
  EXPECT_TRUE(has_line(text, "Type=notify"));
  EXPECT_TRUE(has_line(text, "WatchdogSec=5s"));
  EXPECT_TRUE(has_line(text, "Restart=on-failure"));
  EXPECT_TRUE(has_line(text, "ExecReload=/bin/kill -HUP $MAINPID"));
}

TEST(SystemdUnit, RunsUnprivilegedInASandboxThatAdmitsItsDevices) {
  const std::string text = unit_text();
  for (const char* line :
       {"User=handgrid", "SupplementaryGroups=video dialout",
        "AmbientCapabilities=CAP_NET_BIND_SERVICE", "CapabilityBoundingSet=CAP_NET_BIND_SERVICE",
        "NoNewPrivileges=yes", "ProtectSystem=strict", "PrivateTmp=yes", "DevicePolicy=closed",
        "DeviceAllow=char-video4linux rw", "DeviceAllow=char-gpiochip rw",
        "DeviceAllow=char-ttyAMA rw",
        "RestrictAddressFamilies=AF_UNIX AF_INET AF_INET6 AF_CAN AF_NETLINK"}) {
    EXPECT_TRUE(has_line(text, line)) << line;
  }
}

}  // namespace
