// handgrid calibrate simulate: calibration image sets of the simulated workbench with known
// truth, for trying the calibration steps without hardware and for tests.
#include "algorithms/calibration/charuco_detection.hpp"
#include "base/command_line.hpp"
#include "cli/commands/calibrate_inputs.hpp"
#include "cli/progress_line.hpp"
#include "cli/subcommand.hpp"
#include "simulator/render/calibration_views.hpp"
#include "simulator/render/camera_rig.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <iostream>

namespace handgrid::cli {

int run_calibrate_simulate(const Arguments& args) {
  CommandLine cli(
      "handgrid calibrate simulate",
      "Renders what an integrator would capture on the simulated workbench: DIR/cam0/ and\n"
      "DIR/cam1/ hold a 9x6 board with 25 mm squares held in the air at varied poses,\n"
      "DIR/desk/cam0.png and cam1.png the 9x6 board with 40 mm squares lying on the desk,\n"
      "DIR/truth.yaml the true calibration. Prints the calibrate commands to run on them.\n"
      "With --board charuco:COLSxROWS both boards are ChArUco boards instead, the desk one\n"
      "of 6x5 squares of 70 mm with 52 mm markers of the same dictionary.");
  cli.option("out", "DIR", "folder to create", std::nullopt, true)
      .option("views", "N", "board views per camera", "18")
      .option("seed", "N", "board poses and sensor noise", "1")
      .option("supersample", "N", "rays per pixel along each axis (2 avoids jagged edges)", "2");
  add_board_options(cli, "25");
  if (!cli.parse(args)) return 0;
  const calibration::BoardSpec board = board_from(cli);

  const std::filesystem::path out = cli.get("out");
  const RigCalibration rig = sim::make_rig({});
  const sim::WorkbenchLayout layout;
  sim::RenderOptions options;
  options.seed = static_cast<std::uint64_t>(cli.get_int("seed", 0, 1'000'000'000));
  const sim::CalibrationViewRenderer renderer(rig, layout, options,
                                              static_cast<int>(cli.get_int("supersample", 1, 4)));
  const cv::Size size(rig.image_width, rig.image_height);
  sim::ChessboardTarget air_board;
  air_board.inner_cols = board.inner_cols;
  air_board.inner_rows = board.inner_rows;
  air_board.square_m = board.square_m;
  air_board.marker_m = board.marker_m;
  air_board.dictionary = board.dictionary;
  sim::AirPoseOptions poses_options;
  poses_options.count = static_cast<int>(cli.get_int("views", 3, 200));

  ProgressLine progress("handgrid calibrate simulate: rendering", 2LL * poses_options.count + 2);
  long long done = 0;
  for (int camera = 0; camera < 2; ++camera) {
    poses_options.seed = options.seed * 2 + static_cast<std::uint64_t>(camera);
    const std::vector<sim::BoardPose> poses =
        sim::air_board_poses(rig.cameras[camera], size, air_board, poses_options);
    const std::filesystem::path dir = out / ("cam" + std::to_string(camera));
    std::filesystem::create_directories(dir);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%03zu.png", i);
      cv::imwrite((dir / name).string(),
                  renderer.render(camera, air_board, poses[i], static_cast<std::int64_t>(i)));
      progress.update(++done);
    }
  }
  sim::ChessboardTarget desk_board = air_board;
  desk_board.square_m = 0.04;
  if (board.kind == calibration::BoardKind::charuco) {
    // The cameras see the desk from 1.2-1.5 m at a grazing angle; ArUco needs about 3 px per
    // marker cell, which takes an A2 sheet of 6x5 squares of 70 mm with 52 mm markers.
    desk_board.inner_cols = 5;
    desk_board.inner_rows = 4;
    desk_board.square_m = 0.07;
    desk_board.marker_m = 0.052;
  }
  const sim::BoardPose desk = sim::desk_board_pose(layout, desk_board);
  std::filesystem::create_directories(out / "desk");
  for (int camera = 0; camera < 2; ++camera) {
    cv::imwrite((out / "desk" / ("cam" + std::to_string(camera) + ".png")).string(),
                renderer.render(camera, desk_board, desk, 1000));
    progress.update(++done);
  }
  progress.finish();
  write_calibration_atomically(out / "truth.yaml", rig);

  char origin[64];
  std::snprintf(origin, sizeof origin, "%.4f,%.4f,%.4f", desk.first_corner_m[0],
                desk.first_corner_m[1], desk.first_corner_m[2]);
  const std::string d = out.string();
  std::string board_options;
  if (board.kind == calibration::BoardKind::charuco) {
    char text[160];
    std::snprintf(text, sizeof text, " --board charuco:6x5 --marker-mm 52 --dictionary %s",
                  calibration::charuco_dictionary_name(board.dictionary).c_str());
    board_options = text;
  }
  char air_options[200];
  if (board.kind == calibration::BoardKind::charuco) {
    std::snprintf(air_options, sizeof air_options,
                  " --board %s --square-mm %.1f --marker-mm %.1f --dictionary %s",
                  cli.get("board").c_str(), board.square_m * 1000.0, board.marker_m * 1000.0,
                  calibration::charuco_dictionary_name(board.dictionary).c_str());
  } else {
    std::snprintf(air_options, sizeof air_options, " --board %s --square-mm %.1f",
                  cli.get("board").c_str(), board.square_m * 1000.0);
  }
  std::cout << "wrote " << d << "; calibrate it with:\n"
            << "  handgrid calibrate intrinsics --camera cam0 --images " << d << "/cam0 --out " << d
            << "/intrinsics-cam0.yaml" << air_options << "\n"
            << "  handgrid calibrate intrinsics --camera cam1 --images " << d << "/cam1 --out " << d
            << "/intrinsics-cam1.yaml" << air_options << "\n"
            << "  handgrid calibrate extrinsics --intrinsics0 " << d
            << "/intrinsics-cam0.yaml --intrinsics1 " << d << "/intrinsics-cam1.yaml --image0 " << d
            << "/desk/cam0.png --image1 " << d << "/desk/cam1.png --square-mm "
            << desk_board.square_m * 1000.0 << board_options << " --origin-m " << origin
            << " --out " << d << "/calibration.yaml\n";
  return 0;
}

}  // namespace handgrid::cli
