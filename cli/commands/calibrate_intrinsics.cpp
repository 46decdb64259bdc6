// handgrid calibrate intrinsics: one camera's focal length, principal point and distortion from
// a folder of board views, with the coverage map and a verdict the integrator can act on.
#include "algorithms/calibration/intrinsic_session.hpp"
#include "base/command_line.hpp"
#include "cli/commands/calibrate_inputs.hpp"
#include "cli/progress_line.hpp"
#include "cli/subcommand.hpp"
#include "daemon/console/calibrate_capture.hpp"
#include "drivers/camera/v4l2/v4l2_camera.hpp"

#include <cstdio>
#include <iostream>
#include <optional>

namespace handgrid::cli {

namespace {

void print_report(const calibration::IntrinsicReport& report,
                  const std::vector<calibration::ViewOutcome>& rejected) {
  for (const calibration::ViewOutcome& view : rejected) {
    std::cout << "  skipped " << view.name << ": " << view_rejection_text(view.rejection) << "\n";
  }
  std::cout << "coverage (views per image cell, '.' none):\n";
  for (const std::string& row : report.coverage.text_rows()) std::cout << "  " << row << "\n";
  if (report.fit) {
    const calibration::IntrinsicFit& fit = *report.fit;
    char line[160];
    std::snprintf(line, sizeof line,
                  "fx %.1f fy %.1f px, centre %.1f %.1f px, k1 %.4f k2 %.4f p1 %.5f p2 %.5f\n",
                  fit.K(0, 0), fit.K(1, 1), fit.K(0, 2), fit.K(1, 2), fit.D[0], fit.D[1], fit.D[2],
                  fit.D[3]);
    std::cout << line;
    std::snprintf(line, sizeof line, "reprojection error %.3f px over %zu views\n", fit.rms_px,
                  fit.view_rms_px.size());
    std::cout << line;
    for (std::size_t i = 0; i < fit.view_rms_px.size(); ++i) {
      std::snprintf(line, sizeof line, "  %s %.3f px, tilt %.0f deg\n",
                    report.view_names[i].c_str(), fit.view_rms_px[i],
                    calibration::board_tilt_rad(fit.board_rvec[i]) * 180.0 / CV_PI);
      std::cout << line;
    }
  }
  std::cout << "verdict: " << calibration::verdict_kind_text(report.verdict.kind) << "\n";
  for (const std::string& reason : report.verdict.reasons) std::cout << "  " << reason << "\n";
  for (const int view : report.verdict.outlier_views) {
    std::cout << "  outlier: " << report.view_names[static_cast<std::size_t>(view)] << "\n";
  }
}

int finish_and_write(const CommandLine& cli, const calibration::IntrinsicSession& session,
                     const std::vector<calibration::ViewOutcome>& rejected) {
  const calibration::IntrinsicReport report = session.finish();
  print_report(report, rejected);
  if (report.fit) {
    const std::string camera = cli.get("camera");
    const std::filesystem::path out = cli.has("out")
                                          ? std::filesystem::path(cli.get("out"))
                                          : std::filesystem::path("intrinsics-" + camera + ".yaml");
    CameraIntrinsics intrinsics{camera, session.image_size(), {}, report.fit->rms_px};
    intrinsics.calibration.K = report.fit->K;
    intrinsics.calibration.D = report.fit->D;
    write_intrinsics(out, intrinsics);
    std::cout << "wrote " << out.string() << "\n";
  }
  return report.verdict.kind == calibration::IntrinsicVerdictKind::good ? 0 : 3;
}

int run_live_capture(const CommandLine& cli, const calibration::BoardSpec& board,
                     drivers::Camera& camera, const daemon::LiveCaptureOptions& options) {
  camera.start();
  daemon::LiveIntrinsicCapture capture(camera, board, options);
  std::cout << "handgrid calibrate intrinsics: capturing from " << camera.name()
            << "; hold the board still in one place after another, tilted, into every corner\n"
            << std::flush;
  std::optional<daemon::LiveCaptureEnd> end;
  while (!(end = capture.step(std::chrono::milliseconds(500)))) {
    if (capture.take_news()) std::cout << "  " << capture.progress_text() << "\n" << std::flush;
  }
  camera.stop();
  std::cout << "handgrid calibrate intrinsics: capture ended ("
            << daemon::live_capture_end_text(*end) << "): " << capture.progress_text() << "\n";
  if (capture.session() == nullptr) {
    std::cout << "verdict: "
              << calibration::verdict_kind_text(
                     calibration::IntrinsicVerdictKind::collect_more_views)
              << "\n  no frame came from " << camera.name()
              << " (check `handgrid cams` and the --mode)\n";
    return 3;
  }
  return finish_and_write(cli, *capture.session(), {});
}

}  // namespace

int run_calibrate_intrinsics(const Arguments& args) {
  CommandLine cli(
      "handgrid calibrate intrinsics",
      "Calibrates one camera's lens from a folder of chessboard views (20 or so, the board\n"
      "held still, filling every part of the image and tilted up to 45 degrees). Blurred and\n"
      "repeated views are skipped. Prints the reprojection error per view, a coverage map and\n"
      "a verdict (good / collect more views / poor fit) and writes the intrinsics. Exits 3\n"
      "when the verdict is not good. With --device the views come live from a V4L2 camera:\n"
      "hold the board still in one place after another; a view is kept once the board has\n"
      "been still for a few frames and differs from the views kept so far, until --views are\n"
      "kept and every region of the image is covered, or --timeout-s passes.");
  cli.option("camera", "NAME", "camera the views are from (cam0, cam1)", std::nullopt, true)
      .option("images", "DIR", "folder of board views (.png, .jpg)")
      .option("device", "PATH", "live V4L2 camera instead, e.g. /dev/handgrid-cam0")
      .option("mode", "MODE", "--device: capture mode", "yuyv 640x480@30")
      .option("views", "N", "--device: views to keep", "15")
      .option("timeout-s", "S", "--device: give up after this long", "180")
      .option("out", "FILE", "intrinsics to write (default intrinsics-NAME.yaml)");
  add_board_options(cli, "25");
  if (!cli.parse(args)) return 0;

  const calibration::BoardSpec board = board_from(cli);
  if (cli.has("device") == cli.has("images")) {
    throw UsageError("give either --images DIR (a folder of views) or --device PATH (a camera)");
  }
  if (cli.has("device")) {
    const std::optional<drivers::CaptureMode> mode = drivers::parse_capture_mode(cli.get("mode"));
    if (!mode) {
      throw UsageError("--mode " + cli.get("mode") +
                       ": expected FORMAT WIDTHxHEIGHT@FPS, e.g. \"yuyv 640x480@30\" (see "
                       "`handgrid cams`)");
    }
    drivers::V4l2CameraConfig config;
    config.device = cli.get("device");
    config.mode = *mode;
    drivers::V4l2Camera camera(config, [](const std::string& line) {
      std::cerr << "handgrid calibrate intrinsics: " << line << "\n";
    });
    daemon::LiveCaptureOptions options;
    options.target_views = static_cast<int>(cli.get_int("views", 3, 200));
    options.timeout = std::chrono::seconds(cli.get_int("timeout-s", 1, 3600));
    return run_live_capture(cli, board, camera, options);
  }
  const std::vector<std::filesystem::path> files = image_files(cli.get("images"));
  const cv::Mat first = read_image_file(files.front());
  ProgressLine progress("handgrid calibrate intrinsics: detecting the board",
                        static_cast<long long>(files.size()));
  calibration::IntrinsicSession session(board, first.size(), {},
                                        [&](const calibration::IntrinsicProgress& step) {
                                          if (!step.fitting) progress.update(step.offered);
                                        });
  std::vector<calibration::ViewOutcome> rejected;
  for (const std::filesystem::path& file : files) {
    const cv::Mat image = read_image_file(file);
    if (image.size() != first.size()) {
      throw std::runtime_error(
          file.string() + " is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
          " but " + files.front().string() + " is " + std::to_string(first.cols) + "x" +
          std::to_string(first.rows) + " (capture every view at the camera's working resolution)");
    }
    const calibration::ViewOutcome outcome = session.offer(image, file.filename().string());
    if (outcome.rejection != calibration::ViewRejection::none) rejected.push_back(outcome);
  }
  progress.finish();
  std::cout << "handgrid calibrate intrinsics: fitting " << session.accepted_views() << " of "
            << files.size() << " views\n";
  return finish_and_write(cli, session, rejected);
}

}  // namespace handgrid::cli
