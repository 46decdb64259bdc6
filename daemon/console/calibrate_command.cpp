// One command with steps, so the integrator types `calibrate` to see where they are and what to
// do next. Results stay pending in memory until `calibrate save`: a half-done calibration never
// replaces a working one.
#include "daemon/console/calibrate_command.hpp"

#include "algorithms/calibration/board_text.hpp"
#include "algorithms/calibration/corner_detection.hpp"
#include "algorithms/calibration/extrinsics.hpp"
#include "base/install_paths.hpp"
#include "formats/calibration_file.hpp"

#include <cstdio>
#include <optional>
#include <sstream>

namespace handgrid::daemon {

namespace {

struct PendingIntrinsics {
  CameraCalibration camera;  // K and D
  cv::Size image_size;
  double rms_px = 0.0;
  calibration::IntrinsicVerdictKind verdict = calibration::IntrinsicVerdictKind::collect_more_views;
};

struct PendingExtrinsics {
  RigCalibration rig;
  bool good = false;
};

struct CalibrationWork {
  CalibrateCommandSetup setup;
  calibration::BoardText board;
  std::optional<PendingIntrinsics> intrinsics[2];
  std::optional<PendingExtrinsics> extrinsics;
  // The capture under way.
  std::unique_ptr<drivers::Camera> camera;
  std::unique_ptr<LiveIntrinsicCapture> capture;
  int capture_camera = -1;
  int capture_generation = 0;
};

// Owned by a capture's stream: when the console drops the stream (a key pressed), the capture
// ends with it and stops the daemon copying frames for it. A later capture is left alone.
struct CaptureGuard {
  std::shared_ptr<CalibrationWork> work;
  int generation = 0;
  ~CaptureGuard() {
    if (!work || work->capture_generation != generation) return;
    work->capture.reset();
    work->camera.reset();
  }
};

ConsoleReply text(std::string t) { return ConsoleReply{std::move(t), {}}; }

std::string board_line(const calibration::BoardText& board) {
  char line[160];
  if (board.board.rfind("charuco:", 0) == 0) {
    std::snprintf(line, sizeof line, "board %s, squares %.1f mm, markers %.1f mm, %s\n",
                  board.board.c_str(), board.square_mm, board.marker_mm, board.dictionary.c_str());
  } else {
    std::snprintf(line, sizeof line, "board %s inner corners, squares %.1f mm\n",
                  board.board.c_str(), board.square_mm);
  }
  return line;
}

std::string status(const CalibrationWork& work) {
  std::string s = "calibration steps (docs/installation.md):\n  " + board_line(work.board);
  for (int camera = 0; camera < 2; ++camera) {
    s += "  1." + std::to_string(camera + 1) + " calibrate intrinsics cam" +
         std::to_string(camera) + "   ";
    if (const auto& done = work.intrinsics[camera]) {
      char line[96];
      std::snprintf(line, sizeof line, "done: %.3f px, %s\n", done->rms_px,
                    calibration::verdict_kind_text(done->verdict));
      s += line;
    } else {
      s += "to do (hold the board before cam" + std::to_string(camera) + ")\n";
    }
  }
  s += "  2   calibrate extrinsics X,Y,Z [YAW]  ";
  s += work.extrinsics ? (work.extrinsics->good ? "done: good\n" : "done: redo (see its report)\n")
                       : "to do (board flat on the desk, its first corner at X,Y,Z m)\n";
  s += "  3   calibrate save           writes " + work.setup.calibration_file.string() +
       " (needs unlock)\n";
  return s;
}

std::vector<std::string> capture_lines(const calibration::IntrinsicReport& report) {
  std::vector<std::string> lines;
  lines.push_back("coverage (views per image cell, '.' none):");
  for (const std::string& row : report.coverage.text_rows()) lines.push_back("  " + row);
  if (report.fit) {
    char line[160];
    std::snprintf(line, sizeof line, "fx %.1f fy %.1f px, centre %.1f %.1f px, error %.3f px",
                  report.fit->K(0, 0), report.fit->K(1, 1), report.fit->K(0, 2),
                  report.fit->K(1, 2), report.fit->rms_px);
    lines.push_back(line);
  }
  lines.push_back(std::string("verdict: ") + calibration::verdict_kind_text(report.verdict.kind));
  for (const std::string& reason : report.verdict.reasons) lines.push_back("  " + reason);
  return lines;
}

ConsoleReply start_intrinsics(const std::shared_ptr<CalibrationWork>& work,
                              const std::vector<std::string>& args) {
  if (args.size() < 3 || args.size() > 4 || (args[2] != "cam0" && args[2] != "cam1")) {
    return text("usage: calibrate intrinsics cam0|cam1 [VIEWS]\n");
  }
  std::string error;
  const calibration::BoardSpec board = calibration::board_from_text(work->board, error);
  if (!error.empty()) return text("calibrate: " + error + " (set it with `calibrate board`)\n");
  LiveCaptureOptions options = work->setup.capture;
  if (args.size() == 4) {
    try {
      options.target_views = std::stoi(args[3]);
    } catch (const std::exception&) {
      return text("calibrate: VIEWS " + args[3] + " is not a number\n");
    }
  }
  const int camera = args[2] == "cam0" ? 0 : 1;
  work->capture.reset();
  work->camera = work->setup.frames->watch(static_cast<std::size_t>(camera));
  work->capture = std::make_unique<LiveIntrinsicCapture>(*work->camera, board, options);
  work->capture_camera = camera;
  // Built in place: a temporary guard's destructor would end the capture at once.
  auto guard = std::make_shared<CaptureGuard>();
  guard->work = work;
  guard->generation = ++work->capture_generation;
  ConsoleReply reply;
  reply.text = "capturing " + args[2] + ": hold the board still in one place after another, " +
               "tilted, into every corner of the image (any key stops)\n";
  reply.stream = [work, guard]() -> std::string {
    if (!work->capture) return "";
    const auto budget_end = std::chrono::steady_clock::now() + std::chrono::milliseconds(150);
    std::optional<LiveCaptureEnd> end;
    std::string out;
    while (!end && std::chrono::steady_clock::now() < budget_end) {
      end = work->capture->step(std::chrono::milliseconds(50));
      if (work->capture->take_news()) out += "  " + work->capture->progress_text() + "\n";
    }
    if (!end) return out;
    out += std::string("capture ended: ") + live_capture_end_text(*end) + "\n";
    const calibration::IntrinsicSession* session = work->capture->session();
    if (session == nullptr) {
      out += "no frame came from cam" + std::to_string(work->capture_camera) +
             " (`cams` shows its state)\n";
    } else {
      const calibration::IntrinsicReport report = session->finish();
      for (const std::string& line : capture_lines(report)) out += line + "\n";
      if (report.fit) {
        PendingIntrinsics done;
        done.camera.K = report.fit->K;
        done.camera.D = report.fit->D;
        done.image_size = session->image_size();
        done.rms_px = report.fit->rms_px;
        done.verdict = report.verdict.kind;
        work->intrinsics[work->capture_camera] = done;
      }
    }
    out += "(press a key; `calibrate` shows the next step)\n";
    work->capture.reset();
    work->camera.reset();
    return out;
  };
  return reply;
}

// One frame of a camera as grey, waiting up to `wait`; empty when none came.
cv::Mat grab_gray(FrameTap& frames, std::size_t camera, std::chrono::milliseconds wait) {
  const std::unique_ptr<drivers::Camera> tapped = frames.watch(camera);
  drivers::CameraFrame frame;
  cv::Mat gray;
  if (tapped->next(frame, wait) == drivers::CaptureStatus::frame) frame_to_gray(frame, gray);
  return gray;
}

ConsoleReply run_extrinsics(CalibrationWork& work, const std::vector<std::string>& args) {
  if (args.size() < 3 || args.size() > 4) {
    return text("usage: calibrate extrinsics X,Y,Z [YAW_DEG]  (the board's first corner, m)\n");
  }
  calibration::DeskBoardPlacement placement;
  char c1 = 0, c2 = 0;
  std::istringstream in(args[2]);
  cv::Vec3d& p = placement.first_corner_m;
  if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || !in.eof()) {
    return text("calibrate: " + args[2] + ": expected X,Y,Z in metres, e.g. 0.2,0.1,0.003\n");
  }
  if (args.size() == 4) {
    try {
      placement.yaw_rad = std::stod(args[3]) * CV_PI / 180.0;
    } catch (const std::exception&) {
      return text("calibrate: YAW_DEG " + args[3] + " is not a number\n");
    }
  }
  std::string error;
  const calibration::BoardSpec board = calibration::board_from_text(work.board, error);
  if (!error.empty()) return text("calibrate: " + error + " (set it with `calibrate board`)\n");
  if (!board.has_distinct_ends()) {
    return text("calibrate: the ends of a " + work.board.board +
                " board look alike; use one whose inner-corner counts add up to an odd number\n");
  }
  std::optional<RigCalibration> current;
  try {
    current = formats::read_calibration(work.setup.calibration_file);
  } catch (const std::exception&) {
    current.reset();  // intrinsics must then come from this session's captures
  }
  RigCalibration rig;
  std::vector<calibration::CameraPose> poses;
  std::vector<calibration::BoardView> views;
  std::string out;
  for (std::size_t camera = 0; camera < 2; ++camera) {
    const std::string name = "cam" + std::to_string(camera);
    CameraCalibration intrinsics;
    if (work.intrinsics[camera]) {
      intrinsics = work.intrinsics[camera]->camera;
    } else if (current && current->cameras.size() == 2) {
      intrinsics = current->cameras[camera];
    } else {
      return text("calibrate: " + name + " has no intrinsics yet: `calibrate intrinsics " + name +
                  "` first\n");
    }
    const cv::Mat gray = grab_gray(*work.setup.frames, camera, work.setup.frame_wait);
    if (gray.empty()) return text("calibrate: no frame from " + name + " (`cams` shows why)\n");
    rig.image_width = gray.cols;
    rig.image_height = gray.rows;
    const calibration::BoardDetection detection = calibration::detect_board(gray, board);
    const auto view = detection.found && detection.corners.size() >= 6 && !detection.collinear
                          ? calibration::canonical_view(gray, detection.view(), board)
                          : std::nullopt;
    if (!view) {
      return text("calibrate: " + name +
                  " does not see the board (all of a chessboard, or 6 corners of a ChArUco "
                  "board; light it evenly)\n");
    }
    poses.push_back(calibration::solve_camera_pose(intrinsics, *view, board, placement));
    views.push_back(*view);
    intrinsics.R = poses.back().R;
    intrinsics.t = poses.back().t;
    rig.cameras.push_back(intrinsics);
    char line[160];
    const cv::Vec3d& c = poses.back().centre_m;
    std::snprintf(line, sizeof line, "%s at x %.3f y %.3f z %.3f m, %zu corners, %.3f px\n",
                  name.c_str(), c[0], c[1], c[2], view->corners.size(), poses.back().rms_px);
    out += line;
  }
  const calibration::BoardAgreement agreement = calibration::board_agreement(
      rig.cameras, views, calibration::board_corners_world_m(board, placement));
  const calibration::ExtrinsicVerdict verdict = calibration::judge_extrinsics(poses, agreement);
  char line[160];
  std::snprintf(line, sizeof line, "the cameras agree on %d corners within %.1f mm on average\n",
                agreement.corners, agreement.mean_error_m * 1000.0);
  out += line;
  out += std::string("verdict: ") + (verdict.good ? "good" : "redo") + "\n";
  for (const std::string& reason : verdict.reasons) out += "  " + reason + "\n";
  out += verdict.good ? "next: `unlock PIN`, then `calibrate save`\n"
                      : "(`calibrate save anyway` keeps it regardless)\n";
  work.extrinsics = PendingExtrinsics{rig, verdict.good};
  return text(out);
}

ConsoleReply run_save(CalibrationWork& work, const CommandInterpreter& interpreter,
                      const std::vector<std::string>& args) {
  if (!interpreter.unlocked()) return text("calibrate save: locked; `unlock PIN` first\n");
  if (!work.extrinsics)
    return text("calibrate save: nothing to save; `calibrate extrinsics` first\n");
  const bool anyway = args.size() == 3 && args[2] == "anyway";
  if (!work.extrinsics->good && !anyway) {
    return text(
        "calibrate save: the extrinsics verdict is `redo`; redo them, or `calibrate save "
        "anyway`\n");
  }
  save_calibration_keeping_backup(work.setup.calibration_file, work.extrinsics->rig);
  return text("saved " + work.setup.calibration_file.string() + " (the previous one is " +
              work.setup.calibration_file.string() + ".bak); restart handgridd to track with it\n");
}

ConsoleReply set_board(CalibrationWork& work, const std::vector<std::string>& args) {
  if (args.size() < 4 || args.size() > 6) {
    return text(
        "usage: calibrate board COLSxROWS SQUARE_MM | charuco:COLSxROWS SQUARE_MM "
        "MARKER_MM [DICTIONARY]\n");
  }
  calibration::BoardText board;
  board.board = args[2];
  try {
    board.square_mm = std::stod(args[3]);
    if (args.size() >= 5) board.marker_mm = std::stod(args[4]);
  } catch (const std::exception&) {
    return text("calibrate: sizes are millimetres, e.g. 25 or 24.5\n");
  }
  if (args.size() == 6) board.dictionary = args[5];
  std::string error;
  calibration::board_from_text(board, error);
  if (!error.empty()) return text("calibrate: " + error + "\n");
  work.board = board;
  return text(board_line(board));
}

}  // namespace

std::filesystem::path calibration_file_of(const DaemonConfig& config) {
  if (!config.v4l2_calibration.empty()) return config.v4l2_calibration;
  if (!config.source.empty()) return config.source.parent_path() / "calibration.yaml";
  return config_dir() / "calibration.yaml";
}

void save_calibration_keeping_backup(const std::filesystem::path& file, const RigCalibration& rig) {
  const std::filesystem::path part = file.string() + ".part";
  formats::write_calibration(part, rig);
  if (std::filesystem::exists(file)) {
    std::filesystem::copy_file(file, file.string() + ".bak",
                               std::filesystem::copy_options::overwrite_existing);
  }
  std::filesystem::rename(part, file);
}

void add_calibrate_command(CommandInterpreter& interpreter, CalibrateCommandSetup setup) {
  auto work = std::make_shared<CalibrationWork>();
  work->setup = std::move(setup);
  interpreter.add(
      {"calibrate", "calibrate [board|intrinsics|extrinsics|save ...]",
       "calibrate the cameras step by step (`calibrate` shows the steps); save needs unlock", false,
       [work, &interpreter](const std::vector<std::string>& args) {
         if (args.size() == 1 || args[1] == "status") return text(status(*work));
         if (args[1] == "board") return set_board(*work, args);
         if (args[1] == "save") return run_save(*work, interpreter, args);
         const bool uses_cameras = args[1] == "intrinsics" || args[1] == "extrinsics";
         if (uses_cameras && !work->setup.frames) {
           return text("calibrate: the daemon's cameras are not available to the console\n");
         }
         if (args[1] == "intrinsics") return start_intrinsics(work, args);
         if (args[1] == "extrinsics") return run_extrinsics(*work, args);
         return text("calibrate: no step '" + args[1] + "' (type calibrate)\n");
       }});
}

}  // namespace handgrid::daemon
