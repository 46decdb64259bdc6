// handgrid calibrate-skin: learns the skin histogram from a recording whose hands are known (its
// truth, or regions or masks marked per camera) against the rest of each frame, writes it as a
// skin model file and reports how well it segments the frames it was not learned from.
#include "algorithms/tracker/skin_calibration.hpp"
#include "base/command_line.hpp"
#include "cli/progress_line.hpp"
#include "cli/subcommand.hpp"
#include "formats/recording.hpp"
#include "formats/skin_model_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace handgrid::cli {
namespace {

constexpr const char* kProgram = "handgrid calibrate-skin";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  return parts;
}

// --region x,y,w,h/x,y,w,h: one rectangle per camera, in calibration order.
std::vector<cv::Mat> region_masks(const std::string& text, std::size_t cameras, cv::Size size) {
  const std::vector<std::string> rectangles = split(text, '/');
  if (rectangles.size() != cameras) {
    throw UsageError(std::string(kProgram) + ": --region '" + text + "' gives " +
                     std::to_string(rectangles.size()) + " rectangles; the recording has " +
                     std::to_string(cameras) +
                     " cameras (expected x,y,w,h per camera, "
                     "separated by '/')");
  }
  std::vector<cv::Mat> masks;
  for (const std::string& rectangle : rectangles) {
    const std::vector<std::string> fields = split(rectangle, ',');
    int v[4] = {0, 0, 0, 0};
    bool ok = fields.size() == 4;
    for (std::size_t i = 0; ok && i < 4; ++i) {
      char* end = nullptr;
      const long value = std::strtol(fields[i].c_str(), &end, 10);
      ok = !fields[i].empty() && *end == '\0' && value >= 0 && value <= 100000;
      v[i] = static_cast<int>(value);
    }
    const cv::Rect box(v[0], v[1], v[2], v[3]);
    if (!ok || box.area() == 0 || (box & cv::Rect(cv::Point(), size)) != box) {
      throw UsageError(std::string(kProgram) + ": --region rectangle '" + rectangle +
                       "' is not x,y,w,h of a non-empty rectangle inside the " +
                       std::to_string(size.width) + "x" + std::to_string(size.height) + " images");
    }
    cv::Mat mask(size, CV_8U, cv::Scalar(0));
    mask(box).setTo(255);
    masks.push_back(mask);
  }
  return masks;
}

// --mask FILE/FILE: one image per camera, non-zero where the hands are.
std::vector<cv::Mat> mask_images(const std::string& text, std::size_t cameras, cv::Size size) {
  const std::vector<std::string> files = split(text, '/');
  if (files.size() != cameras) {
    throw UsageError(std::string(kProgram) + ": --mask '" + text + "' names " +
                     std::to_string(files.size()) + " images; the recording has " +
                     std::to_string(cameras) +
                     " cameras (expected one mask image per camera, "
                     "separated by '/')");
  }
  std::vector<cv::Mat> masks;
  for (const std::string& file : files) {
    cv::Mat mask = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (mask.empty()) {
      throw std::runtime_error(std::string(kProgram) + ": cannot read mask image " + file +
                               " (expected a PNG, white where the hands are)");
    }
    if (mask.size() != size) {
      throw std::runtime_error(std::string(kProgram) + ": mask image " + file + " is " +
                               std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                               ", the recording's images are " + std::to_string(size.width) + "x" +
                               std::to_string(size.height));
    }
    cv::threshold(mask, mask, 0, 255, cv::THRESH_BINARY);
    masks.push_back(mask);
  }
  return masks;
}

struct Labels {
  cv::Mat hand;        // where the hands are (or may be)
  cv::Mat background;  // where no skin is expected
};

// The background sample keeps a margin around the hands: wrists and the edge of a marked region
// are skin-coloured too.
cv::Mat background_of(const cv::Mat& hand, int margin_px) {
  cv::Mat grown;
  cv::dilate(
      hand, grown,
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin_px + 1, 2 * margin_px + 1)));
  return grown == 0;
}

struct Evaluation {
  tracker::MaskOverlap overlap;
  double background_px = 0, background_skin_px = 0;
  void add(const cv::Mat& mask, const Labels& labels) {
    overlap.add(mask, labels.hand);
    background_px += cv::countNonZero(labels.background);
    background_skin_px += cv::countNonZero(mask & labels.background);
  }
  double false_skin() const { return background_px > 0 ? background_skin_px / background_px : 0; }
};

}  // namespace

int run_calibrate_skin(const Arguments& args) {
  CommandLine cli(
      kProgram,
      "Learns the tracker's skin model (a hue-saturation histogram) from a recording in which\n"
      "the hands' positions are known, and writes it as a skin model file (docs/skin-model.md)\n"
      "for tracker.skin_model. The hands are taken from the recording's truth.csv (a disc of\n"
      "--hand-radius-m around each palm), or from --region or --mask for a real camera, where\n"
      "the worker keeps both hands inside the marked area. Colours the rest of each frame shows\n"
      "(desk, walls, clothing) are rejected. Every --hold-out'th frame pair is kept out of the\n"
      "learning and used to report the intersection over union of the learned and the default\n"
      "model's skin masks with the hand areas, and the fraction of background called skin.");
  cli.positional("DIR", "recording folder (handgrid-recording/1)")
      .option("out", "FILE", "skin model file to write (replaced atomically)", std::nullopt, true)
      .option("region", "X,Y,W,H/...", "hand rectangle per camera, in pixels, '/' between cameras")
      .option("mask", "FILE/...", "hand mask image per camera (white = hand), '/' between them")
      .option("hand-radius-m", "R", "radius around a truth palm centre that covers the hand",
              "0.08")
      .option("stride", "N", "use every N'th frame pair", "2")
      .option("hold-out", "K", "keep every K'th used frame pair for the report", "5")
      .option("threshold", "P", "skin probability the report's masks are cut at", "0.4");
  if (!cli.parse(args)) return 0;

  const formats::RecordingReader recording = formats::RecordingReader::open(cli.get("DIR"));
  const std::size_t cameras = recording.info().cameras.size();
  const cv::Size size(recording.info().width, recording.info().height);
  if (cli.has("region") && cli.has("mask")) {
    throw UsageError(std::string(kProgram) + ": give at most one of --region and --mask");
  }
  std::vector<cv::Mat> fixed_hands;
  if (cli.has("region")) fixed_hands = region_masks(cli.get("region"), cameras, size);
  if (cli.has("mask")) fixed_hands = mask_images(cli.get("mask"), cameras, size);
  if (fixed_hands.empty() && recording.truth().empty()) {
    throw UsageError(std::string(kProgram) + ": recording " + recording.dir().string() +
                     " has no truth.csv; mark the hands with --region or --mask");
  }
  const double radius_m = cli.get_double("hand-radius-m", 0.02, 0.5);
  const auto stride = static_cast<std::size_t>(cli.get_int("stride", 1, 1000));
  const auto hold_out = static_cast<std::size_t>(cli.get_int("hold-out", 2, 1000));
  const auto threshold = static_cast<float>(cli.get_double("threshold", 0.01, 1.0));
  const int margin_px = std::max(8, size.width / 40);

  std::vector<const formats::TruthRow*> truth_of_frame;
  if (fixed_hands.empty()) {
    for (const formats::TruthRow& row : recording.truth()) {
      const auto index = static_cast<std::size_t>(row.frame);
      if (truth_of_frame.size() <= index) truth_of_frame.resize(index + 1, nullptr);
      truth_of_frame[index] = &row;
    }
  }
  const auto labels_of = [&](std::int64_t frame, std::size_t camera) -> std::optional<Labels> {
    Labels labels;
    if (!fixed_hands.empty()) {
      labels.hand = fixed_hands[camera];
    } else {
      const auto index = static_cast<std::size_t>(frame);
      if (index >= truth_of_frame.size() || truth_of_frame[index] == nullptr) return std::nullopt;
      std::vector<cv::Vec3d> palms;
      for (const auto& palm : {truth_of_frame[index]->left_m, truth_of_frame[index]->right_m}) {
        if (palm) palms.push_back(*palm);
      }
      if (palms.empty()) return std::nullopt;
      const CameraCalibration& calibration = recording.calibration().cameras[camera];
      labels.hand = tracker::hand_region_mask(calibration, size, palms, radius_m);
      // Twice the radius keeps the wrists out of the background sample.
      labels.background = tracker::hand_region_mask(calibration, size, palms, 2 * radius_m) == 0;
      return labels;
    }
    labels.background = background_of(labels.hand, margin_px);
    return labels;
  };

  // Learn from the used frames that are not held out; the held-out ones are read again for the
  // report once the model exists (a long recording's frames do not fit in memory).
  const auto& frames = recording.frames();
  struct HeldOut {
    std::int64_t frame;
    std::size_t camera;
  };
  std::vector<HeldOut> held_out;
  tracker::SkinHistogramLearner learner;
  ProgressLine progress(std::string(kProgram) + ": learning",
                        static_cast<long long>((frames.size() + stride - 1) / stride));
  for (std::size_t i = 0, used = 0; i < frames.size(); i += stride, ++used) {
    for (std::size_t c = 0; c < cameras; ++c) {
      const std::optional<Labels> labels = labels_of(frames[i].frame, c);
      if (!labels || cv::countNonZero(labels->hand) == 0) continue;
      if (used % hold_out == hold_out - 1) {
        held_out.push_back({frames[i].frame, c});
      } else {
        learner.add(recording.read_image(c, frames[i].frame), labels->hand, labels->background);
      }
    }
    progress.update(static_cast<long long>(used + 1));
  }
  progress.finish();
  if (learner.hand_pixels() == 0) {
    throw std::runtime_error(std::string(kProgram) + ": no frame pair of " +
                             recording.dir().string() +
                             " shows a hand where it is marked; check the truth or the regions");
  }
  const tracker::SkinModel learned = learner.model();

  std::ostringstream source;
  source << "handgrid calibrate-skin " << recording.dir().string() << ", "
         << static_cast<long long>(learner.hand_pixels()) << " hand-area and "
         << static_cast<long long>(learner.background_pixels()) << " background pixels";
  formats::write_skin_model(cli.get("out"), learned, source.str());

  Evaluation learned_score, default_score;
  const tracker::SkinModel fallback = tracker::SkinModel::default_model();
  for (const HeldOut& held : held_out) {
    const cv::Mat bgr = recording.read_image(held.camera, held.frame);
    const Labels labels = *labels_of(held.frame, held.camera);
    learned_score.add(learned.skin_mask(bgr, threshold), labels);
    default_score.add(fallback.skin_mask(bgr, threshold), labels);
  }
  char report[512];
  std::snprintf(report, sizeof report,
                "%s: wrote %s\n"
                "  on %zu held-out camera frames: IoU with the hand areas %.3f (default model "
                "%.3f), background called skin %.2f%% (default %.2f%%)\n",
                kProgram, cli.get("out").c_str(), held_out.size(), learned_score.overlap.iou(),
                default_score.overlap.iou(), 100.0 * learned_score.false_skin(),
                100.0 * default_score.false_skin());
  std::cout << report;
  if (fixed_hands.empty()) {
    std::cout << "  (truth gives discs around the palms, not exact hand outlines: an IoU near "
                 "the hands' share of their discs is the best reachable)\n";
  }
  return 0;
}

}  // namespace handgrid::cli
