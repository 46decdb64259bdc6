// The systemd unit as systemd itself reads it (`systemd-analyze verify`), and the settings the
// appliance depends on: notify + watchdog, the service user, the capability for port 502, and
// the sandbox letting through exactly the device and socket kinds handgridd drives.
#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using handgrid::test::ProgramRun;
using handgrid::test::run_program;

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

  const ProgramRun verify =
      run_program("systemd-analyze verify --man=no '" + (dir / "handgridd.service").string() + "'");
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  EXPECT_EQ(verify.output, "");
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

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The board file's camera port (`cam0: ID_PATH`), as udev names it.
std::string board_camera_port(const std::string& board, const std::string& camera) {
  const std::string text = read_text(fs::path(HANDGRID_SOURCE_DIR) / "board" / board);
  const std::string key = "  " + camera + ": ";
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  const auto start = at + key.size();
  return text.substr(start, text.find_first_of(" \n", start) - start);
}

TEST(UdevRules, NameEachCameraByTheBoardFilesPort) {
  const std::string rules = read_text(fs::path(HANDGRID_SOURCE_DIR) / "systemd/60-handgrid.rules");
  for (const char* camera : {"cam0", "cam1"}) {
    const std::string port = board_camera_port("raspberry-pi-4.yaml", camera);
    ASSERT_FALSE(port.empty()) << camera;
    const std::string rule = "SUBSYSTEM==\"video4linux\", ATTR{index}==\"0\", ENV{ID_PATH}==\"" +
                             port + "\", SYMLINK+=\"handgrid-" + camera + "\"";
    EXPECT_NE(rules.find(rule), std::string::npos) << rule;
  }
  EXPECT_NE(rules.find("SUBSYSTEM==\"gpio\", KERNEL==\"gpiochip*\", GROUP=\"handgrid\""),
            std::string::npos);
}

TEST(NetworkdCan, SetsTheBitRateAndBusOffRestart) {
  const std::string network =
      read_text(fs::path(HANDGRID_SOURCE_DIR) / "systemd/80-handgrid-can.network");
  EXPECT_TRUE(has_line(network, "Name=can0"));
  EXPECT_TRUE(has_line(network, "BitRate=500K"));
  EXPECT_TRUE(has_line(network, "RestartSec=100ms"));
}

}  // namespace
