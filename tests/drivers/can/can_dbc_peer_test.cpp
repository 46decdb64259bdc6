// The CAN codec against a real DBC reader: canmatrix loads config/handgrid.dbc, decodes our
// frames and compares every signal with the state they were made from; it also encodes the
// controller's command frames, which our decoder must read as the DBC means them.
#include "drivers/can/can_frame_codec.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace handgrid::drivers {
namespace {

const std::filesystem::path kSource = HANDGRID_SOURCE_DIR;
const std::filesystem::path kPeer = kSource / "tests/drivers/can/can_dbc_peer.py";
const std::filesystem::path kDbc = kSource / "config/handgrid.dbc";

std::string hex(const CanFrame& frame) {
  std::string out;
  char byte[3];
  for (std::size_t i = 0; i < frame.size; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", frame.data[i]);
    out += byte;
  }
  return out;
}

// One line of the peer's input: the frame and, for each of its signals, the state's value in
// the signal's physical unit.
std::string line(std::uint32_t base, const CanFrame& frame,
                 const std::vector<std::pair<std::string, double>>& signals) {
  std::ostringstream out;
  out.precision(12);
  out << "frame " << std::hex << base << ' ' << frame.id << ' ' << hex(frame) << std::dec;
  for (const auto& [name, value] : signals) out << ' ' << name << '=' << value;
  return out.str();
}

std::vector<std::string> describe(const ApplianceState& s, std::uint8_t alive, std::uint32_t base) {
  const auto bit = [&](std::uint16_t mask) { return (s.fault_bits & mask) ? 1.0 : 0.0; };
  std::vector<std::string> lines;
  lines.push_back(line(base, encode_status(s, alive, base),
                       {{"Health", static_cast<double>(s.health)},
                        {"TrackingEnabled", s.tracking_enabled},
                        {"LeftValid", s.left.valid},
                        {"RightValid", s.right.valid},
                        {"AliveCounter", alive & 0x0F},
                        {"FaultCameraLost", bit(fault_camera_lost)},
                        {"FaultCameraDegraded", bit(fault_camera_degraded)},
                        {"FaultTrackingStalled", bit(fault_tracking_stalled)},
                        {"FaultHeartbeatLost", bit(fault_heartbeat_lost)},
                        {"FaultOutput", bit(fault_output)},
                        {"FaultRecognitionOff", bit(fault_recognition_off)},
                        {"FaultTrackingDisabled", bit(fault_tracking_disabled)},
                        {"FaultConfig", bit(fault_config)},
                        {"FrameCounter", s.frame_counter & 0xFFFF},
                        {"FrameRate", s.frame_rate_hz},
                        {"TaskModel", s.task_model}}));
  for (const HandSide side : {HandSide::left, HandSide::right}) {
    const HandState& h = side == HandSide::left ? s.left : s.right;
    const std::string hand = side == HandSide::left ? "Left" : "Right";
    const double counter = s.frame_counter & 0xFF;
    lines.push_back(line(base, encode_position(s, side, base),
                         {{hand + "PosX", h.position_m[0] * 1000},
                          {hand + "PosY", h.position_m[1] * 1000},
                          {hand + "PosZ", h.position_m[2] * 1000},
                          {hand + "PosValid", h.valid},
                          {hand + "PosOneCamera", h.one_camera},
                          {hand + "PosFrameCounter", counter}}));
    lines.push_back(line(base, encode_velocity(s, side, base),
                         {{hand + "VelX", h.velocity_m_s[0] * 1000},
                          {hand + "VelY", h.velocity_m_s[1] * 1000},
                          {hand + "VelZ", h.velocity_m_s[2] * 1000},
                          {hand + "VelValid", h.valid},
                          {hand + "VelOneCamera", h.one_camera},
                          {hand + "VelFrameCounter", counter}}));
    lines.push_back(line(base, encode_action(s, side, base),
                         {{hand + "Action", static_cast<double>(h.action)},
                          {hand + "ActionDecided", h.action_decided},
                          {hand + "ActionConfidence", h.action_confidence * 100},
                          {hand + "LastStep", static_cast<double>(h.last_step)},
                          {hand + "StepsCompleted", h.steps_completed}}));
  }
  return lines;
}

ApplianceState running_state() {
  ApplianceState s;
  s.health = Health::running;
  s.tracking_enabled = true;
  s.frame_counter = 987654;
  s.frame_rate_hz = 59.5;
  s.task_model = 2;
  s.left = {true, {0.412, -0.087, 0.153}, {0.61, -1.204, 0.0}, true, Action::grasp_cube, 0.93,
            17,   Action::reach_cube};
  s.right = {true,  {0.955, 0.318, 0.021}, {-0.35, 0.0, 2.75},  true, Action::assemble,
             0.414, 4000000000u,           Action::retract_bolt};
  s.right.one_camera = true;
  return s;
}

ApplianceState fault_state() {
  ApplianceState s;
  s.health = Health::fault;
  s.fault_bits = 0xFF;
  s.tracking_enabled = false;
  s.frame_counter = 0xFFFFFFFF;
  s.frame_rate_hz = 0;
  s.task_model = 255;
  s.left = {false, {-1.5, -0.25, -0.004}, {-3.1, 0.0015, -0.02}, false, Action::idle, 0,
            0,     Action::idle};
  s.right = {false, {32.767, -32.768, 0}, {0, 0, 0}, true, Action::retract_cube, 1.0,
             1,     Action::retract_cube};
  return s;
}

// A file of this test process's own, so parallel test runs never share one.
std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) /
         ("handgrid_can_" + std::to_string(::getpid()) + "_" + name);
}

std::string run(const std::string& command) {
  const std::string output_file = scratch("peer.out").string();
  const int rc = std::system((command + " >" + output_file + " 2>&1").c_str());
  std::ifstream in(output_file);
  std::stringstream text;
  text << in.rdbuf();
  return "exit " + std::to_string(rc) + "\n" + text.str();
}

TEST(CanDbcPeer, CanmatrixDecodesEverySignalOfOurFramesToThePublishedState) {
  const std::filesystem::path frames = scratch("frames.txt");
  std::ofstream out(frames);
  std::size_t signals = 0;
  for (const auto& [state, alive, base] :
       std::vector<std::tuple<ApplianceState, std::uint8_t, std::uint32_t>>{
           {running_state(), 5, 0x100},
           {fault_state(), 31, 0x100},
           {running_state(), 9, 0x300},
           {fault_state(), 0, 0x000}}) {
    for (const std::string& l : describe(state, alive, base)) {
      out << l << '\n';
      signals += static_cast<std::size_t>(std::count(l.begin(), l.end(), '='));
    }
  }
  out.close();
  const std::string result = run("/usr/bin/python3 " + kPeer.string() + " decode " + kDbc.string() +
                                 " " + frames.string());
  EXPECT_NE(result.find("exit 0\n"), std::string::npos) << result;
  EXPECT_NE(result.find("checked " + std::to_string(signals) + " signals in 28 frames, 0 "),
            std::string::npos)
      << result;
}

std::string kind_name(const DecodedCommand& d) {
  if (d.result == CommandDecoding::no_op) return "no_op";
  if (d.result != CommandDecoding::command) return "not a command";
  switch (d.command.kind) {
    case ControllerCommand::Kind::set_tracking:
      return "set_tracking";
    case ControllerCommand::Kind::reset_steps:
      return "reset_steps";
    case ControllerCommand::Kind::select_task_model:
      return "select_task_model";
    case ControllerCommand::Kind::heartbeat:
      return "heartbeat";
  }
  return "?";
}

TEST(CanDbcPeer, CommandFramesCanmatrixEncodesDecodeToTheirMeaning) {
  const std::filesystem::path commands = scratch("commands.txt");
  const std::string result = run("/usr/bin/python3 " + kPeer.string() + " encode-commands " +
                                 kDbc.string() + " " + commands.string());
  ASSERT_NE(result.find("exit 0\n"), std::string::npos) << result;
  std::ifstream in(commands);
  std::string word, id, data, kind;
  std::uint32_t value = 0;
  int checked = 0;
  while (in >> word >> id >> data >> kind >> value) {
    CanFrame frame;
    frame.id = static_cast<std::uint32_t>(std::stoul(id, nullptr, 16));
    frame.size = static_cast<std::uint8_t>(data.size() / 2);
    for (std::size_t i = 0; i < frame.size; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
    }
    const DecodedCommand decoded = decode_command(frame, kDefaultCanIdBase);
    EXPECT_EQ(kind_name(decoded), kind) << id << '#' << data;
    if (decoded.result == CommandDecoding::command) {
      EXPECT_EQ(decoded.command.value, value) << id << '#' << data;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 8) << result;
}

}  // namespace
}  // namespace handgrid::drivers
