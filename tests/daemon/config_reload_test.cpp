// Board files under the configuration, which keys change live, and the running configuration:
// SIGHUP reloads that are rejected or accepted, `config set` edits and `config save`.
#include "daemon/config/live_config.hpp"
#include "tests/daemon/config_problems.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace handgrid::daemon {
namespace {

using test::problems_of;

TEST(BoardFile, ItsValuesAreTheDefaultsAndTheFileOverridesThem) {
  const DaemonConfig config = parse_config(
      "board: raspberry-pi-4\noutputs:\n  lights:\n    red: 5\nconsole:\n  baud: 9600\n",
      "site/handgrid.yaml");
  // board/raspberry-pi-4.yaml: chip pinctrl-bcm2711, lines 17/27/22, UART /dev/ttyAMA0,
  // can0, RS-485 on /dev/ttyUSB0.
  EXPECT_EQ(config.board, "raspberry-pi-4");
  EXPECT_EQ(config.lights_chip, "pinctrl-bcm2711");
  EXPECT_EQ(config.lights.green.offset, 17u);
  EXPECT_EQ(config.lights.amber.offset, 27u);
  EXPECT_EQ(config.lights.blue.offset, 27u);
  EXPECT_EQ(config.lights.red.offset, 5u);  // the file's, not the board's 22
  EXPECT_EQ(config.console_device, "/dev/ttyAMA0");
  EXPECT_EQ(config.console_baud, 9600);  // the file's, not the board's 115200
  EXPECT_EQ(config.can.interface, "can0");
  EXPECT_EQ(config.modbus.rtu.device, "/dev/ttyUSB0");
  EXPECT_EQ(config_value(config, "outputs.lights.green"), "17");
}

TEST(BoardFile, TheDevelopmentHostLeavesTheConsoleAlone) {
  const DaemonConfig config = parse_config("board: x86-dev-host\n", "a.yaml");
  EXPECT_EQ(config.lights_chip, "handgrid-sim");
  EXPECT_EQ(config.lights.red.offset, 2u);
  EXPECT_EQ(config.can.interface, "vcan0");
  // Its console.uart is empty: no console unless the file names one.
  EXPECT_EQ(config.console_device, "");
}

TEST(BoardFile, AnUnknownBoardIsReportedWithWhereBoardsAre) {
  const std::string message = problems_of("board: commodore-64\n");
  EXPECT_NE(message.find("site/handgrid.yaml: board: no board 'commodore-64': "), std::string::npos)
      << message;
  EXPECT_NE(message.find("commodore-64.yaml does not exist"), std::string::npos) << message;
  EXPECT_NE(problems_of("board: ../etc/passwd\n").find("is not a board name"), std::string::npos);
}

TEST(ConfigKeys, ChangesAreLiveOrNeedARestart) {
  const DaemonConfig before = parse_config("log:\n  level: info\n", "a.yaml");
  const DaemonConfig after = parse_config(
      "log:\n  level: debug\n  hand_positions_hz: 10\ntracker:\n  scale_level: 2\n", "a.yaml");
  // hand_positions_hz: 10 is its default, so it did not change.
  const std::vector<std::pair<std::string, KeyChange>> expected = {
      {"tracker.scale_level", KeyChange::restart}, {"log.level", KeyChange::live}};
  EXPECT_EQ(changed_keys(before, after), expected);
  EXPECT_EQ(config_value(after, "log.level"), "debug");
  EXPECT_EQ(config_value(after, "grid.step_m"), "0.05");
  EXPECT_FALSE(config_value(after, "grid.colour").has_value());
}

TEST(ConfigKeys, SettingAKeyKeepsTheOthers) {
  const std::string edited = yaml_with_value(
      "# site file\ngrid:\n  step_m: 0.04\nlog:\n  level: info\n", "log.level", "warning");
  const DaemonConfig config = parse_config(edited, "a.yaml");
  EXPECT_EQ(config.log_level, "warning");
  EXPECT_EQ(config.grid_step_m, 0.04);
  const DaemonConfig created =
      parse_config(yaml_with_value("", "outputs.modbus.tcp.port", "1503"), "a.yaml");
  EXPECT_EQ(created.modbus.tcp.port, 1503);
  EXPECT_THROW(yaml_with_value("", "grid.colour", "red"), std::invalid_argument);
}

class LiveConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / "live_config";
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    file_ = dir_ / "handgrid.yaml";
    write("log:\n  level: info\n");
  }
  void write(const std::string& text) { std::ofstream(file_) << text; }
  std::string read(const std::filesystem::path& file) { return read_text_file(file); }

  std::unique_ptr<LiveConfig> make() {
    return std::make_unique<LiveConfig>(
        load_config(file_), [this](const DaemonConfig& c) { live_level_ = c.log_level; },
        [this](bool rejected) { rejected_ = rejected; });
  }

  std::filesystem::path dir_, file_;
  std::string live_level_;
  bool rejected_ = false;
};

TEST_F(LiveConfigFile, ABrokenFileIsRejectedAndTheOldValuesStay) {
  auto live = make();
  EXPECT_EQ(live_level_, "info");
  write("log:\n  level: loud\ngrid:\n  step_m: fast\n");
  const std::string outcome = live->reload_from_file();
  EXPECT_NE(outcome.find("rejected, still running on the previous configuration"),
            std::string::npos)
      << outcome;
  // Every problem, each with its position.
  EXPECT_NE(outcome.find(file_.string() + ":2:10: log.level: 'loud' is not allowed"),
            std::string::npos)
      << outcome;
  EXPECT_NE(outcome.find(file_.string() + ":4:11: grid.step_m: 'fast' is not a number"),
            std::string::npos)
      << outcome;
  EXPECT_TRUE(live->rejected());
  EXPECT_TRUE(rejected_);
  EXPECT_EQ(live->applied()->log_level, "info");
  EXPECT_EQ(live_level_, "info");

  write("log:\n  level: debug\ntracker:\n  scale_level: 2\n");
  const std::string accepted = live->reload_from_file();
  EXPECT_EQ(accepted, "reload of " + file_.string() +
                          " accepted; applied now: log.level; needs a restart to take effect: "
                          "tracker.scale_level");
  EXPECT_FALSE(live->rejected());
  EXPECT_FALSE(rejected_);
  EXPECT_EQ(live_level_, "debug");
}

TEST_F(LiveConfigFile, SaveWritesTheEditedValuesAndKeepsTheOldFile) {
  auto live = make();
  const std::string before = read(file_);
  const std::string edited = yaml_with_value(live->editable_text(), "log.level", "warning");
  live->accept_unsaved(parse_config(edited, file_), edited);
  EXPECT_EQ(live_level_, "warning");
  EXPECT_EQ(read(file_), before) << "set must not write the file";
  const std::string saved = live->save();
  EXPECT_NE(saved.find("saved to " + file_.string()), std::string::npos) << saved;
  EXPECT_EQ(read(file_.string() + ".bak"), before);
  EXPECT_EQ(load_config(file_).log_level, "warning");
  EXPECT_FALSE(std::filesystem::exists(file_.string() + ".new"));
  EXPECT_EQ(live->save(), "nothing to save: no `config set` since the last save or reload");
}

}  // namespace
}  // namespace handgrid::daemon
