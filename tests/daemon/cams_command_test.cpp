// The console's `cams` on two cameras, one streaming and one lost, at chosen times: what a field
// engineer reads, with rates worked out by hand.
#include "daemon/console/cams_command.hpp"

#include <gtest/gtest.h>

namespace handgrid::daemon {
namespace {

using namespace std::chrono_literals;

TEST(CamsCommand, EachCameraWithItsStateModeOrErrorAndRate) {
  const auto t0 = std::chrono::steady_clock::time_point{} + 100s;
  auto now = t0;
  std::vector<CameraReport> cameras(2);
  cameras[0].name = "/dev/handgrid-cam0";
  cameras[0].health = {drivers::CameraState::streaming, 120, 3, 0,
                       "streaming yuyv 640x480@30 from UVC Camera"};
  cameras[1].name = "/dev/handgrid-cam1";
  cameras[1].health = {drivers::CameraState::lost, 40, 0, 2,
                       "no frame for 2000 ms (stalled stream)"};
  const ConsoleCommand cams = cams_command([&] { return cameras; },
                                           [] {
                                             return PairingCounters{5, 7};
                                           },
                                           [&] { return now; });

  now = t0 + 4s;  // 120 frames in 4 s since the command was made: 30 fps; 40 in 4 s: 10 fps
  EXPECT_EQ(cams.run({"cams"}).text,
            "cam0 /dev/handgrid-cam0: streaming, 120 frames, 30.0 fps, 3 dropped, 0 reopen "
            "attempts\n"
            "  mode: streaming yuyv 640x480@30 from UVC Camera\n"
            "cam1 /dev/handgrid-cam1: lost, 40 frames, 10.0 fps, 0 dropped, 2 reopen attempts\n"
            "  last error: no frame for 2000 ms (stalled stream)\n"
            "dropped by capture: 5, left unpaired: 7\n");

  // Two seconds later: cam0 delivered 50 more (25 fps), the lost cam1 none.
  now += 2s;
  cameras[0].health.frames = 170;
  const std::string second = cams.run({"cams"}).text;
  EXPECT_NE(second.find("170 frames, 25.0 fps"), std::string::npos) << second;
  EXPECT_NE(second.find("40 frames, 0.0 fps"), std::string::npos) << second;

  EXPECT_EQ(cams.run({"cams", "extra"}).text, "usage: cams\n");
}

}  // namespace
}  // namespace handgrid::daemon
