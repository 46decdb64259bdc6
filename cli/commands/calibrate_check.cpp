// handgrid calibrate check: the aiming check after mounting or whenever the tracker looks off.
// Projects the volume of interest and the table zones into both views, reports how much of each
// every camera sees, writes annotated snapshots, and with the board laid back at its calibration
// place tells whether a camera has moved.
#include "algorithms/calibration/aiming.hpp"
#include "algorithms/calibration/board_movement.hpp"
#include "base/command_line.hpp"
#include "cli/commands/calibrate_inputs.hpp"
#include "cli/subcommand.hpp"
#include "daemon/config/daemon_config.hpp"
#include "formats/calibration_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cstdio>
#include <iostream>

namespace handgrid::cli {

namespace {

// A world segment drawn through the lens model: sampled, so distortion bends it as it should.
void draw_segment(cv::Mat& image, const CameraCalibration& camera, const cv::Vec3d& a,
                  const cv::Vec3d& b, const cv::Scalar& colour, int thickness) {
  constexpr int kSteps = 24;
  std::vector<cv::Point> run;
  auto flush = [&] {
    if (run.size() > 1) cv::polylines(image, run, false, colour, thickness, cv::LINE_AA);
    run.clear();
  };
  for (int i = 0; i <= kSteps; ++i) {
    const cv::Vec3d p = a + (b - a) * (static_cast<double>(i) / kSteps);
    const cv::Vec3d c = to_camera(camera, p);
    if (c[2] <= 0.01 || std::hypot(c[0], c[1]) > 1.7 * c[2]) {
      flush();
      continue;
    }
    const cv::Point2d px = project(camera, p);
    run.emplace_back(static_cast<int>(std::lround(px.x)), static_cast<int>(std::lround(px.y)));
  }
  flush();
}

void draw_box(cv::Mat& image, const CameraCalibration& camera, const calibration::WorldBox& box,
              const cv::Scalar& colour) {
  const cv::Vec3d& lo = box.min_m;
  const cv::Vec3d& hi = box.max_m;
  auto corner = [&](int i) {
    return cv::Vec3d(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  };
  for (int i = 0; i < 8; ++i) {
    for (const int bit : {1, 2, 4}) {
      if ((i & bit) == 0) draw_segment(image, camera, corner(i), corner(i | bit), colour, 1);
    }
  }
  const cv::Vec3d label = to_camera(camera, corner(6));
  if (label[2] > 0.01) {
    const cv::Point2d at = project(camera, corner(6));
    cv::putText(image, box.name, cv::Point(static_cast<int>(at.x) + 3, static_cast<int>(at.y) - 3),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
  }
}

void draw_desk_axes(cv::Mat& image, const CameraCalibration& camera) {
  constexpr double kAxisM = 0.2;
  const cv::Vec3d origin(0.0, 0.0, 0.0);
  draw_segment(image, camera, origin, {kAxisM, 0.0, 0.0}, {0, 0, 255}, 2);   // x red
  draw_segment(image, camera, origin, {0.0, kAxisM, 0.0}, {0, 200, 0}, 2);   // y green
  draw_segment(image, camera, origin, {0.0, 0.0, kAxisM}, {255, 80, 0}, 2);  // z blue
}

}  // namespace

int run_calibrate_check(const Arguments& args) {
  CommandLine cli(
      "handgrid calibrate check",
      "Aiming check: projects the volume of interest (grid.origin_m, grid.size_m) and the\n"
      "table zones of a handgridd configuration into both cameras' current views, prints the\n"
      "share of each that every camera sees and writes annotated snapshots (volume box in\n"
      "white, zones in yellow, desk axes x red, y green, z blue). With --origin-m, the board\n"
      "laid back at its calibration place is detected and reprojected: an error over 1.5 px\n"
      "means the camera moved and needs `calibrate extrinsics` again. Exits 3 on any warning.");
  cli.option("calibration", "FILE", "calibration.yaml to check", "calibration.yaml")
      .option("config", "FILE", "handgridd configuration with the volume and zones")
      .option("image0", "IMAGE", "cam0's current view")
      .option("image1", "IMAGE", "cam1's current view")
      .option("recording", "DIR", "take both views from a recording instead")
      .option("frame", "N", "frame of the recording", "0")
      .option("device0", "PATH", "take cam0's view live from this V4L2 camera instead")
      .option("device1", "PATH", "and cam1's from this one")
      .option("mode", "MODE", "capture mode of the live cameras", "yuyv 640x480@30")
      .option("out-dir", "DIR", "folder for the annotated snapshots", ".")
      .option("origin-m", "X,Y,Z", "the board's first corner, as at calibration (movement check)")
      .option("yaw-deg", "DEG", "the board's yaw, as at calibration (movement check)", "0");
  add_board_options(cli, "40");
  if (!cli.parse(args)) return 0;

  const RigCalibration rig = formats::read_calibration(cli.get("calibration"));
  if (rig.cameras.size() < 2) {
    throw std::runtime_error(cli.get("calibration") +
                             " holds fewer than two cameras (run `calibrate extrinsics`)");
  }
  const daemon::DaemonConfig config =
      cli.has("config") ? daemon::load_config(cli.get("config")) : daemon::DaemonConfig{};
  const calibration::WorldBox volume{"volume of interest", config.grid_origin_m,
                                     config.grid_origin_m + config.grid_size_m};
  std::vector<calibration::WorldBox> zones;
  for (const formats::Zone& zone : config.zones)
    zones.push_back({zone.name, zone.min_m, zone.max_m});
  const calibration::AimingReport aiming = calibration::check_aiming(rig, volume, zones);

  char line[200];
  bool warned = !aiming.good;
  auto print_shares = [&](const calibration::BoxVisibility& visibility) {
    std::snprintf(line, sizeof line, "%-20s cam0 %5.1f %%  cam1 %5.1f %%\n",
                  visibility.name.c_str(), visibility.share_per_camera[0] * 100.0,
                  visibility.share_per_camera[1] * 100.0);
    std::cout << line;
  };
  std::cout << "share seen by each camera:\n";
  print_shares(aiming.volume);
  for (const calibration::BoxVisibility& zone : aiming.zones) print_shares(zone);
  for (const std::string& reason : aiming.reasons) std::cout << "warning: " << reason << "\n";

  std::vector<std::string> names;
  std::vector<cv::Mat> images = frame_pair_from(cli, &names);
  if (cli.has("origin-m")) {
    const calibration::BoardSpec board = board_from(cli);
    const calibration::DeskBoardPlacement placement = placement_from(cli);
    for (std::size_t camera = 0; camera < 2; ++camera) {
      cv::Mat gray;
      cv::cvtColor(images[camera], gray, cv::COLOR_BGR2GRAY);
      const std::optional<calibration::MovementCheck> checked =
          calibration::check_board_movement(rig.cameras[camera], gray, board, placement);
      if (!checked) {
        std::cout << "warning: cam" << camera << " does not see the whole board in "
                  << names[camera] << " (lay it back at its calibration place)\n";
        warned = true;
        continue;
      }
      const calibration::MovementCheck& moved = *checked;
      std::snprintf(line, sizeof line,
                    "cam%zu: board reprojects within %.2f px (worst %.2f px)%s\n", camera,
                    moved.rms_px, moved.max_px,
                    moved.moved ? ": the camera has moved, run `calibrate extrinsics` again" : "");
      std::cout << line;
      warned = warned || moved.moved;
    }
  }

  const std::filesystem::path out_dir = cli.get("out-dir");
  std::filesystem::create_directories(out_dir);
  for (std::size_t camera = 0; camera < 2; ++camera) {
    cv::Mat& image = images[camera];
    if (image.size() != cv::Size(rig.image_width, rig.image_height)) {
      throw std::runtime_error(names[camera] + " is not " + std::to_string(rig.image_width) + "x" +
                               std::to_string(rig.image_height) + " like " +
                               cli.get("calibration") + " (capture at the calibrated resolution)");
    }
    draw_box(image, rig.cameras[camera], volume, {255, 255, 255});
    for (const calibration::WorldBox& zone : zones) {
      draw_box(image, rig.cameras[camera], zone, {0, 220, 255});
    }
    draw_desk_axes(image, rig.cameras[camera]);
    const std::filesystem::path file = out_dir / ("check-cam" + std::to_string(camera) + ".png");
    if (!cv::imwrite(file.string(), image)) {
      throw std::runtime_error(file.string() + ": cannot be written (check the folder)");
    }
    std::cout << "wrote " << file.string() << "\n";
  }
  std::cout << "verdict: " << (warned ? "check the warnings above" : "good") << "\n";
  return warned ? 3 : 0;
}

}  // namespace handgrid::cli
