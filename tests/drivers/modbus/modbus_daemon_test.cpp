// handgridd on the embedded simulated replay, read and commanded over Modbus TCP by pymodbus
// and mbpoll: live positions that change, inside the tracked volume, and commands with their
// visible effects.
#include "peer_process.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

namespace handgrid::drivers::modbus {
namespace {

using test::run_command;
using test::run_pymodbus;

std::uint16_t free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

std::vector<int> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<int> values;
  for (int v; in >> v;) values.push_back(v);
  return values;
}

int signed_register(int value) { return value >= 0x8000 ? value - 0x10000 : value; }

class HandgriddOverModbus : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("handgrid-modbus-daemon-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    port_ = std::to_string(free_port());
    std::ofstream(dir_ / "handgrid.yaml")
        // Every frame tracked, however loaded the machine: the replay waits for the tracker.
        << "cameras:\n  replay:\n    speed: max\n"
        << "outputs:\n  modbus:\n    tcp:\n      enabled: true\n      address: 127.0.0.1\n"
        << "      port: " << port_ << "\n      write_allowlist: [127.0.0.1]\n"
        << "    heartbeat_timeout_s: 0\n";
    daemon_ = std::make_unique<test::BackgroundProcess>(
        std::string(HANDGRID_BIN_DIR) + "/handgridd --config " + (dir_ / "handgrid.yaml").string() +
        " > " + (dir_ / "daemon.log").string() + " 2>&1");
  }
  void TearDown() override {
    daemon_.reset();
    std::filesystem::remove_all(dir_);
  }
  // All 60 input registers, or empty when the daemon does not answer (yet).
  std::vector<int> read_inputs() {
    const auto values = numbers(run_pymodbus("tcp " + port_ + " read-input 0 60").output);
    return values.size() == 60 ? values : std::vector<int>{};
  }
  // Reads until `accept` likes the registers, within a generous deadline.
  template <typename Accept>
  std::vector<int> read_until(Accept accept) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
    while (std::chrono::steady_clock::now() < deadline) {
      const auto values = read_inputs();
      if (!values.empty() && accept(values)) return values;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return {};
  }
  std::string log() {
    std::ifstream in(dir_ / "daemon.log");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }

  std::filesystem::path dir_;
  std::string port_;
  std::unique_ptr<test::BackgroundProcess> daemon_;
};

std::uint32_t frame_counter(const std::vector<int>& r) {
  return static_cast<std::uint32_t>(r[2]) << 16 | static_cast<std::uint32_t>(r[3]);
}

// The hand block at `base` holds a position inside the default grid volume (formats.md's world
// frame: x 0.3..1.4 m, y -0.1..0.4 m, z 0..0.3 m), with some slack for the cube's size.
bool inside_volume(const std::vector<int>& r, int base) {
  const int x = signed_register(r[base + 1]), y = signed_register(r[base + 2]),
            z = signed_register(r[base + 3]);
  return x >= 250 && x <= 1450 && y >= -150 && y <= 450 && z >= -50 && z <= 350;
}

std::uint32_t left_steps(const std::vector<int>& r) {
  return static_cast<std::uint32_t>(r[25]) << 16 | static_cast<std::uint32_t>(r[26]);
}

bool health_tracking(const std::vector<int>& r) {
  // Running, or degraded when a loaded machine makes the replay drop frames.
  const int health = r[0] & 0xF;
  return health == 1 || health == 2;
}

TEST_F(HandgriddOverModbus, ServesLiveHandPositionsAndObeysCommands) {
  const auto first =
      read_until([](const std::vector<int>& r) { return health_tracking(r) && (r[16] & 1); });
  ASSERT_FALSE(first.empty()) << log();
  EXPECT_EQ(first[9], 1);  // map version
  EXPECT_TRUE(inside_volume(first, 16)) << first[17] << " " << first[18] << " " << first[19];
  // Later, the left hand tracked again somewhere else.
  const auto later = read_until([&](const std::vector<int>& r) {
    return frame_counter(r) >= frame_counter(first) + 5 && (r[16] & 1) &&
           (r[17] != first[17] || r[18] != first[18] || r[19] != first[19]);
  });
  ASSERT_FALSE(later.empty()) << log();
  EXPECT_TRUE(inside_volume(later, 16)) << later[17] << " " << later[18] << " " << later[19];

  // The README's command.
  const auto mbpoll =
      run_command("mbpoll -m tcp -a 1 -t 3 -r 1 -c 48 -1 -p " + port_ + " 127.0.0.1");
  EXPECT_EQ(mbpoll.exit_code, 0) << mbpoll.output;
  EXPECT_EQ(test::mbpoll_values(mbpoll.output).size(), 48u) << mbpoll.output;

  // Disabled tracking: fault, tracking_disabled, no hands; the holding register reads 0.
  ASSERT_EQ(run_pymodbus("tcp " + port_ + " write 1 0").output, "ok");
  const auto disabled = read_until([](const std::vector<int>& r) { return (r[0] & 0x10) == 0; });
  ASSERT_FALSE(disabled.empty()) << log();
  EXPECT_EQ(disabled[0] & 0x6F, 3);  // fault, neither hand valid
  EXPECT_TRUE(disabled[1] & 0x40);
  EXPECT_EQ(run_pymodbus("tcp " + port_ + " read-holding 1 1").output, "0");
  ASSERT_EQ(run_pymodbus("tcp " + port_ + " write 1 1").output, "ok");
  EXPECT_FALSE(read_until([](const std::vector<int>& r) { return (r[0] & 0x10) != 0; }).empty());

  // A step reset once the left hand has done a few steps, and a task model that does not exist.
  ASSERT_FALSE(read_until([](const std::vector<int>& r) { return left_steps(r) >= 3; }).empty())
      << log();
  ASSERT_EQ(run_pymodbus("tcp " + port_ + " write 2 1").output, "ok");
  ASSERT_EQ(run_pymodbus("tcp " + port_ + " write 3 4").output, "ok");
  EXPECT_EQ(run_pymodbus("tcp " + port_ + " read-holding 3 1").output, "0");
  const auto after_reset = read_until([](const std::vector<int>&) { return true; });
  ASSERT_FALSE(after_reset.empty());

  daemon_.reset();  // SIGTERM: a clean stop
  const std::string text = log();
  EXPECT_NE(text.find("Modbus TCP on 127.0.0.1:" + port_), std::string::npos) << text;
  EXPECT_NE(text.find("the controller disabled tracking"), std::string::npos) << text;
  EXPECT_NE(text.find("the controller enabled tracking"), std::string::npos) << text;
  EXPECT_NE(text.find("task model 4, but only model 0"), std::string::npos) << text;
  EXPECT_NE(text.find("stopped on signal"), std::string::npos) << text;
  // Steps since the reset can be at most the daemon's final count less its count at the reset;
  // without the reset they would be the whole count read before the stop.
  std::smatch reset, finished;
  ASSERT_TRUE(std::regex_search(
      text, reset, std::regex(R"(the controller reset the step counters \(left (\d+),)")))
      << text;
  std::uint32_t final_left = 0;
  const std::regex left_finished(R"(left hand finished \w+ \([0-9.]+ s\), (\d+) steps so far)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), left_finished);
       it != std::sregex_iterator(); ++it) {
    final_left = static_cast<std::uint32_t>(std::stoul((*it)[1]));
  }
  const auto at_reset = static_cast<std::uint32_t>(std::stoul(reset[1]));
  EXPECT_GE(at_reset, 3u);
  EXPECT_LE(left_steps(after_reset), final_left - at_reset) << text;
}

}  // namespace
}  // namespace handgrid::drivers::modbus
