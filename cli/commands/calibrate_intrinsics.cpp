// handgrid calibrate intrinsics: one camera's focal length, principal point and distortion from
// a folder of board views, with the coverage map and a verdict the integrator can act on.
#include "algorithms/calibration/intrinsic_session.hpp"
#include "base/command_line.hpp"
#include "cli/commands/calibrate_inputs.hpp"
#include "cli/progress_line.hpp"
#include "cli/subcommand.hpp"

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

}  // namespace

int run_calibrate_intrinsics(const Arguments& args) {
  CommandLine cli(
      "handgrid calibrate intrinsics",
      "Calibrates one camera's lens from a folder of chessboard views (20 or so, the board\n"
      "held still, filling every part of the image and tilted up to 45 degrees). Blurred and\n"
      "repeated views are skipped. Prints the reprojection error per view, a coverage map and\n"
      "a verdict (good / collect more views / poor fit) and writes the intrinsics. Exits 3\n"
      "when the verdict is not good. Live capture (--device) comes with the V4L2 back end;\n"
      "until then capture into a folder (e.g. with v4l2-ctl or `handgrid` recordings).");
  cli.option("camera", "NAME", "camera the views are from (cam0, cam1)", std::nullopt, true)
      .option("images", "DIR", "folder of board views (.png, .jpg)", std::nullopt, true)
      .option("out", "FILE", "intrinsics to write (default intrinsics-NAME.yaml)");
  add_board_options(cli, "25");
  if (!cli.parse(args)) return 0;

  const calibration::BoardSpec board = board_from(cli);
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
  const calibration::IntrinsicReport report = session.finish();
  print_report(report, rejected);
  if (report.fit) {
    const std::string camera = cli.get("camera");
    const std::filesystem::path out = cli.has("out")
                                          ? std::filesystem::path(cli.get("out"))
                                          : std::filesystem::path("intrinsics-" + camera + ".yaml");
    CameraIntrinsics intrinsics{camera, first.size(), {}, report.fit->rms_px};
    intrinsics.calibration.K = report.fit->K;
    intrinsics.calibration.D = report.fit->D;
    write_intrinsics(out, intrinsics);
    std::cout << "wrote " << out.string() << "\n";
  }
  return report.verdict.kind == calibration::IntrinsicVerdictKind::good ? 0 : 3;
}

}  // namespace handgrid::cli
