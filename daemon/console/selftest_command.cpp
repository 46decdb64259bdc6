// The board for the movement check is named on the command line rather than remembered from
// `calibrate`, because the self-test runs weeks later, after restarts.
#include "daemon/console/selftest_command.hpp"

#include "algorithms/calibration/aiming.hpp"
#include "algorithms/calibration/board_movement.hpp"
#include "algorithms/calibration/board_text.hpp"
#include "algorithms/calibration/extrinsics.hpp"
#include "daemon/console/calibrate_capture.hpp"
#include "formats/calibration_file.hpp"

#include <cstdio>
#include <optional>
#include <sstream>

namespace handgrid::daemon {

namespace {

ConsoleReply text(std::string t) { return ConsoleReply{std::move(t), {}}; }

const char* kUsage =
    "usage: selftest [board=SPEC square-mm=MM [marker-mm=MM dictionary=NAME] at=X,Y,Z "
    "[yaw-deg=DEG]]\n";

struct MovementRequest {
  calibration::BoardText board;
  calibration::DeskBoardPlacement placement;
};

// key=value words; nullopt with `error` on a malformed one, an empty request without `at=`.
std::optional<MovementRequest> movement_request(const std::vector<std::string>& args,
                                                std::string& error, bool& wanted) {
  MovementRequest request;
  request.board.square_mm = 40.0;
  wanted = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::size_t equals = args[i].find('=');
    if (equals == std::string::npos) {
      error = args[i] + ": expected key=value";
      return std::nullopt;
    }
    const std::string key = args[i].substr(0, equals), value = args[i].substr(equals + 1);
    try {
      if (key == "board") {
        request.board.board = value;
      } else if (key == "square-mm") {
        request.board.square_mm = std::stod(value);
      } else if (key == "marker-mm") {
        request.board.marker_mm = std::stod(value);
      } else if (key == "dictionary") {
        request.board.dictionary = value;
      } else if (key == "yaw-deg") {
        request.placement.yaw_rad = std::stod(value) * CV_PI / 180.0;
      } else if (key == "at") {
        char c1 = 0, c2 = 0;
        std::istringstream in(value);
        cv::Vec3d& p = request.placement.first_corner_m;
        if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || !in.eof()) {
          error = "at=" + value + ": expected X,Y,Z in metres";
          return std::nullopt;
        }
        wanted = true;
      } else {
        error = "unknown key " + key;
        return std::nullopt;
      }
    } catch (const std::exception&) {
      error = args[i] + ": not a number";
      return std::nullopt;
    }
  }
  return request;
}

std::string share_line(const calibration::BoxVisibility& visibility) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-20s cam0 %5.1f %%  cam1 %5.1f %%\n",
                visibility.name.c_str(), visibility.share_per_camera[0] * 100.0,
                visibility.share_per_camera[1] * 100.0);
  return line;
}

ConsoleReply run_selftest(const DaemonConfig& config, const SelftestCommandSetup& setup,
                          const std::vector<std::string>& args) {
  std::string error;
  bool movement_wanted = false;
  const std::optional<MovementRequest> request = movement_request(args, error, movement_wanted);
  if (!request) return text("selftest: " + error + "\n" + kUsage);
  RigCalibration rig;
  try {
    rig = formats::read_calibration(setup.calibration_file);
  } catch (const std::exception& e) {
    return text("selftest: " + std::string(e.what()) + " (run `calibrate` first)\n");
  }
  if (rig.cameras.size() != 2) {
    return text("selftest: " + setup.calibration_file.string() + " does not hold two cameras\n");
  }
  const calibration::WorldBox volume{"volume of interest", config.grid_origin_m,
                                     config.grid_origin_m + config.grid_size_m};
  std::vector<calibration::WorldBox> zones;
  for (const formats::Zone& zone : config.zones)
    zones.push_back({zone.name, zone.min_m, zone.max_m});
  const calibration::AimingReport aiming = calibration::check_aiming(rig, volume, zones);
  std::string out = "aiming (" + setup.calibration_file.string() + "), share seen:\n";
  out += share_line(aiming.volume);
  for (const calibration::BoxVisibility& zone : aiming.zones) out += share_line(zone);
  bool warned = !aiming.good;
  for (const std::string& reason : aiming.reasons) out += "warning: " + reason + "\n";

  std::optional<calibration::BoardSpec> board;
  if (movement_wanted) {
    board = calibration::board_from_text(request->board, error);
    if (!error.empty()) return text("selftest: " + error + "\n");
  }
  for (std::size_t camera = 0; camera < 2 && setup.frames; ++camera) {
    const std::string name = "cam" + std::to_string(camera);
    const std::unique_ptr<drivers::Camera> tapped = setup.frames->watch(camera);
    drivers::CameraFrame frame;
    cv::Mat gray;
    if (tapped->next(frame, setup.frame_wait) != drivers::CaptureStatus::frame ||
        !frame_to_gray(frame, gray)) {
      out += "warning: no frame from " + name + " within " +
             std::to_string(setup.frame_wait.count()) + " ms (`cams` shows its state)\n";
      warned = true;
      continue;
    }
    if (gray.size() != cv::Size(rig.image_width, rig.image_height)) {
      out += "warning: " + name + " streams " + std::to_string(gray.cols) + "x" +
             std::to_string(gray.rows) + " but is calibrated at " +
             std::to_string(rig.image_width) + "x" + std::to_string(rig.image_height) + "\n";
      warned = true;
      continue;
    }
    if (!board) continue;
    const std::optional<calibration::MovementCheck> checked =
        calibration::check_board_movement(rig.cameras[camera], gray, *board, request->placement);
    if (!checked) {
      out += "warning: " + name + " does not see the board (lay it back at its place)\n";
      warned = true;
      continue;
    }
    const calibration::MovementCheck& moved = *checked;
    char line[200];
    std::snprintf(line, sizeof line, "%s: board reprojects within %.2f px (worst %.2f px)%s\n",
                  name.c_str(), moved.rms_px, moved.max_px,
                  moved.moved ? ": warning: the camera has moved, run `calibrate` again" : "");
    out += line;
    warned = warned || moved.moved;
  }
  out += std::string("selftest: ") + (warned ? "check the warnings above" : "aiming good") + "\n";
  return text(out);
}

}  // namespace

void add_selftest_command(CommandInterpreter& interpreter, const DaemonConfig& config,
                          SelftestCommandSetup setup) {
  interpreter.add({"selftest", "selftest [board=... at=X,Y,Z]",
                   "aiming check: volume and zones seen by each camera, moved cameras", false,
                   [&config, setup](const std::vector<std::string>& args) {
                     return run_selftest(config, setup, args);
                   }});
}

}  // namespace handgrid::daemon
