// handgrid bench: our pipeline against a plain OpenCV float implementation of the same steps, on
// the same frames in one process, interleaved over several rounds.
#include "algorithms/tracker/halved_skin_lookup.hpp"
#include "algorithms/tracker/halved_skin_rows.hpp"
#include "algorithms/tracker/hand_kalman.hpp"
#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"
#include "algorithms/tracker/skin_lookup.hpp"
#include "base/command_line.hpp"
#include "cli/subcommand.hpp"
#include "formats/recording.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>

namespace handgrid::cli {
namespace {

// Wall time, or this thread's CPU time: on a machine shared with other jobs the latter leaves
// out the time the thread waits for a core, which the wall clock charges to whichever stage ran.
class StageClock {
 public:
  explicit StageClock(bool cpu_time) : cpu_time_(cpu_time) {}
  double now_us() const {
    timespec t{};
    clock_gettime(cpu_time_ ? CLOCK_THREAD_CPUTIME_ID : CLOCK_MONOTONIC, &t);
    return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
  }
  double us_since(double start_us) const { return now_us() - start_us; }

 private:
  bool cpu_time_;
};

// Microseconds per frame pair of each stage, and the whole.
struct StageTimes {
  double convert_us = 0, scale_us = 0, skin_us = 0, cells_us = 0, kalman_us = 0;
  double total() const { return convert_us + scale_us + skin_us + cells_us + kalman_us; }
  void keep_minimum(const StageTimes& o) {
    convert_us = std::min(convert_us, o.convert_us);
    scale_us = std::min(scale_us, o.scale_us);
    skin_us = std::min(skin_us, o.skin_us);
    cells_us = std::min(cells_us, o.cells_us);
    kalman_us = std::min(kalman_us, o.kalman_us);
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();

using FramePairs = std::vector<std::vector<cv::Mat>>;

class OurPipeline {
 public:
  OurPipeline(const RigCalibration& rig, const tracker::TrackerConfig& config)
      : rectangles_(tracker::ScreenRectangles::build(rig, config.grid, 1)),
        colours_(tracker::SkinModel::default_model(), config.skin_threshold),
        lookup_(colours_),
        occupancy_(config.min_cameras_seeing),
        masks_(rig.cameras.size()) {}

  const char* variant(tracker::ImageFormat format) const { return lookup_.row_variant(format); }

  // The scale space is fused into the skin lookup: its time is in skin_us, scale_us stays 0.
  StageTimes run(const FramePairs& pairs, tracker::ImageFormat format, const StageClock& clock) {
    StageTimes t;
    for (const auto& images : pairs) {
      double start = clock.now_us();
      for (std::size_t c = 0; c < images.size(); ++c) {
        lookup_.mask_half(images[c], format, masks_[c]);
      }
      t.skin_us += clock.us_since(start);
      start = clock.now_us();
      occupancy_.compute(rectangles_, masks_, likelihood_);
      t.cells_us += clock.us_since(start);
      start = clock.now_us();
      for (tracker::HandKalman& k : kalman_) {
        k.predict(1.0 / 60.0);
        k.update({0.8, 0.1, 0.1});
      }
      t.kalman_us += clock.us_since(start);
    }
    return t;
  }

 private:
  tracker::ScreenRectangles rectangles_;
  tracker::SkinLookup colours_;
  tracker::HalvedSkinLookup lookup_;
  tracker::OccupancyLikelihoodQ16 occupancy_;
  std::vector<cv::Mat> masks_;
  std::vector<tracker::LikelihoodQ16> likelihood_;
  tracker::HandKalman kalman_[2];
};

class OpencvReference {
 public:
  OpencvReference(const RigCalibration& rig, const tracker::TrackerConfig& config)
      : rectangles_(tracker::ScreenRectangles::build(rig, config.grid, 1)),
        threshold_(config.skin_threshold),
        cameras_(rig.cameras.size()) {
    const tracker::SkinModel model = tracker::SkinModel::default_model();
    const int sizes[] = {model.hue_bins(), model.saturation_bins()};
    histogram_.create(2, sizes, CV_32F);
    for (int h = 0; h < sizes[0]; ++h) {
      for (int s = 0; s < sizes[1]; ++s) histogram_.at<float>(h, s) = model.bin_probability(h, s);
    }
    for (cv::KalmanFilter& k : kalman_) {
      // Constant velocity in 3D: state x y z vx vy vz, position measured.
      k.init(6, 3, 0, CV_64F);
      cv::setIdentity(k.transitionMatrix);
      for (int i = 0; i < 3; ++i) k.transitionMatrix.at<double>(i, i + 3) = 1.0 / 60.0;
      k.measurementMatrix = cv::Mat::zeros(3, 6, CV_64F);
      for (int i = 0; i < 3; ++i) k.measurementMatrix.at<double>(i, i) = 1.0;
      cv::setIdentity(k.processNoiseCov, cv::Scalar::all(1e-4));
      cv::setIdentity(k.measurementNoiseCov, cv::Scalar::all(1e-4));
      cv::setIdentity(k.errorCovPost, cv::Scalar::all(1.0));
    }
  }

  // A camera's native frames go through cv::cvtColor to BGR first (convert_us).
  StageTimes run(const FramePairs& pairs, tracker::ImageFormat format, const StageClock& clock) {
    StageTimes t;
    const float hue_range[] = {0, 180}, saturation_range[] = {0, 256};
    const float* ranges[] = {hue_range, saturation_range};
    const int channels[] = {0, 1};
    for (const auto& images : pairs) {
      double start = clock.now_us();
      for (std::size_t c = 0; c < images.size(); ++c) {
        if (format == tracker::ImageFormat::bgr) {
          cameras_[c].bgr = images[c];
        } else {
          cv::cvtColor(images[c], cameras_[c].bgr,
                       format == tracker::ImageFormat::yuyv ? cv::COLOR_YUV2BGR_YUYV
                                                            : cv::COLOR_YUV2BGR_I420);
        }
      }
      t.convert_us += clock.us_since(start);
      start = clock.now_us();
      for (std::size_t c = 0; c < images.size(); ++c) {
        const cv::Mat& bgr = cameras_[c].bgr;
        cv::resize(bgr, cameras_[c].scaled, {bgr.cols / 2, bgr.rows / 2}, 0, 0, cv::INTER_AREA);
      }
      t.scale_us += clock.us_since(start);
      start = clock.now_us();
      for (Camera& cam : cameras_) {
        cv::cvtColor(cam.scaled, cam.hsv, cv::COLOR_BGR2HSV);
        cv::calcBackProject(&cam.hsv, 1, channels, histogram_, cam.probability, ranges, 1.0);
        cv::threshold(cam.probability, cam.mask, threshold_ - 1e-6, 255.0, cv::THRESH_BINARY);
      }
      t.skin_us += clock.us_since(start);
      start = clock.now_us();
      for (Camera& cam : cameras_) cv::integral(cam.mask, cam.integral, CV_64F);
      likelihood_.resize(static_cast<std::size_t>(rectangles_.cell_count()));
      for (int cell = 0; cell < rectangles_.cell_count(); ++cell) {
        double product = 1.0;
        int seeing = 0;
        for (std::size_t c = 0; c < cameras_.size(); ++c) {
          const tracker::ScreenRectangle& r = rectangles_.at(static_cast<int>(c), cell);
          if (!r.visible()) continue;
          ++seeing;
          const cv::Mat& s = cameras_[c].integral;
          const double sum = s.at<double>(r.y1, r.x1) - s.at<double>(r.y0, r.x1) -
                             s.at<double>(r.y1, r.x0) + s.at<double>(r.y0, r.x0);
          product *= sum / 255.0 / r.area_px;
        }
        likelihood_[static_cast<std::size_t>(cell)] = seeing >= 2 ? product : 0.0;
      }
      t.cells_us += clock.us_since(start);
      start = clock.now_us();
      const cv::Mat measurement = (cv::Mat_<double>(3, 1) << 0.8, 0.1, 0.1);
      for (cv::KalmanFilter& k : kalman_) {
        k.predict();
        k.correct(measurement);
      }
      t.kalman_us += clock.us_since(start);
    }
    return t;
  }

 private:
  struct Camera {
    cv::Mat bgr, scaled, hsv, probability, mask, integral;
  };
  tracker::ScreenRectangles rectangles_;
  double threshold_;
  cv::Mat histogram_;
  std::vector<Camera> cameras_;
  std::vector<double> likelihood_;
  cv::KalmanFilter kalman_[2];
};

std::string stages_json(const StageTimes& t) {
  char text[256];
  std::snprintf(text, sizeof text,
                "{\"convert_us\":%.1f,\"scale_us\":%.1f,\"skin_us\":%.1f,\"cells_us\":%.1f,"
                "\"kalman_us\":%.2f}",
                t.convert_us, t.scale_us, t.skin_us, t.cells_us, t.kalman_us);
  return text;
}

// A camera's native frame with the picture of `bgr`: I420 as OpenCV converts it, YUYV with the
// same samples (each chroma row serves two picture rows).
cv::Mat in_format(const cv::Mat& bgr, tracker::ImageFormat format) {
  if (format == tracker::ImageFormat::bgr) return bgr;
  cv::Mat i420;
  cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
  if (format == tracker::ImageFormat::i420) return i420;
  const int w = bgr.cols, h = bgr.rows;
  const std::uint8_t* luma = i420.ptr<std::uint8_t>(0);
  const std::uint8_t* u = luma + static_cast<std::size_t>(w) * h;
  const std::uint8_t* v = u + static_cast<std::size_t>(w) * h / 4;
  cv::Mat yuyv(h, w, CV_8UC2);
  for (int y = 0; y < h; ++y) {
    std::uint8_t* out = yuyv.ptr<std::uint8_t>(y);
    for (int x = 0; x < w / 2; ++x) {
      out[4 * x] = luma[y * w + 2 * x];
      out[4 * x + 1] = u[(y / 2) * (w / 2) + x];
      out[4 * x + 2] = luma[y * w + 2 * x + 1];
      out[4 * x + 3] = v[(y / 2) * (w / 2) + x];
    }
  }
  return yuyv;
}

tracker::ImageFormat format_named(const std::string& name) {
  if (name == "bgr") return tracker::ImageFormat::bgr;
  if (name == "yuyv") return tracker::ImageFormat::yuyv;
  if (name == "i420") return tracker::ImageFormat::i420;
  throw UsageError("handgrid bench: --format '" + name + "' is not bgr, yuyv or i420");
}

}  // namespace

int run_bench(const Arguments& args) {
  CommandLine cli(
      "handgrid bench",
      "Times our tracker stages (scale space fused into the colour-cell lookup, integer\n"
      "integral images and Q16 cells, our Kalman filters) against a plain OpenCV float version\n"
      "of the same steps (cv::resize, cvtColor HSV, calcBackProject, threshold,\n"
      "cv::integral, per-cell double likelihood, cv::KalmanFilter) at scale level 1,\n"
      "on the same frames held in memory, alternating the two every round. Each\n"
      "stage's figure is its fastest round, in microseconds per frame pair; the whole\n"
      "tracker (with split, refinement and tracks) is timed too.");
  cli.option("recording", "DIR", "recording whose frames to use", std::nullopt, true)
      .option("frames", "N", "frame pairs to load", "120")
      .option("rounds", "N", "rounds, each running both pipelines over all frames", "5")
      .option("format", "F",
              "pixel layout fed to both sides: bgr (recordings), yuyv (V4L2 cameras) or i420 "
              "(decoded MJPEG); the reference converts yuyv and i420 to BGR with cvtColor",
              "bgr")
      .flag("cpu-time",
            "time each stage in this thread's CPU time instead of wall time (for a machine "
            "shared with other jobs)")
      .flag("json", "print one JSON line");
  if (!cli.parse(args)) return 0;
  const formats::RecordingReader recording = formats::RecordingReader::open(cli.get("recording"));
  const auto wanted = static_cast<std::size_t>(cli.get_int("frames", 1, 100000));
  const int rounds = static_cast<int>(cli.get_int("rounds", 1, 1000));
  const tracker::ImageFormat format = format_named(cli.get("format"));
  const std::size_t count = std::min(wanted, recording.frames().size());
  FramePairs pairs(count);
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t c = 0; c < recording.info().cameras.size(); ++c) {
      pairs[i].push_back(in_format(recording.read_image(c, recording.frames()[i].frame), format));
    }
  }
  tracker::TrackerConfig config;
  config.scale_level = 1;
  OurPipeline ours(recording.calibration(), config);
  OpencvReference reference(recording.calibration(), config);
  config.fixed_point = true;
  tracker::HandTracker tracker(recording.calibration(), config,
                               tracker::SkinModel::default_model());

  const StageClock clock(cli.get_flag("cpu-time"));
  StageTimes best_ours{kInf, kInf, kInf, kInf, kInf}, best_reference{kInf, kInf, kInf, kInf, kInf};
  double best_tracker_us = kInf;
  const double n = static_cast<double>(count);
  for (int round = 0; round < rounds; ++round) {
    StageTimes a = ours.run(pairs, format, clock), b = reference.run(pairs, format, clock);
    for (double* v : {&a.convert_us, &a.scale_us, &a.skin_us, &a.cells_us, &a.kalman_us,
                      &b.convert_us, &b.scale_us, &b.skin_us, &b.cells_us, &b.kalman_us}) {
      *v /= n;
    }
    best_ours.keep_minimum(a);
    best_reference.keep_minimum(b);
    const double start = clock.now_us();
    for (std::size_t i = 0; i < count; ++i) {
      tracker.update(pairs[i], format, recording.frames()[i].t_us + round * 1000000000LL);
    }
    best_tracker_us = std::min(best_tracker_us, clock.us_since(start) / n);
  }
  const double speedup = best_reference.total() / best_ours.total();
  if (cli.get_flag("json")) {
    std::printf(
        "{\"frames\":%zu,\"format\":\"%s\",\"rows\":\"%s\",\"pipeline_us_per_pair\":%.1f,\"opencv_"
        "reference_us_per_"
        "pair\":%.1f,"
        "\"speedup\":%.2f,\"clock\":\"%s\",\"whole_tracker_us_per_pair\":%.1f,\"stages\":{"
        "\"pipeline\":%s,"
        "\"opencv_reference\":%s}}\n",
        count, cli.get("format").c_str(), ours.variant(format), best_ours.total(),
        best_reference.total(), speedup, cli.get_flag("cpu-time") ? "thread_cpu" : "wall",
        best_tracker_us, stages_json(best_ours).c_str(), stages_json(best_reference).c_str());
    return 0;
  }
  std::printf(
      "%zu frame pairs (%s, %s rows), %d rounds, fastest round per stage, us (%s) per frame "
      "pair\n",
      count, cli.get("format").c_str(), ours.variant(format), rounds,
      cli.get_flag("cpu-time") ? "thread CPU time" : "wall time");
  std::printf("  stage         ours   opencv\n");
  std::printf("  convert    (fused)  %7.1f  (opencv: to BGR)\n", best_reference.convert_us);
  std::printf("  scale      (fused)  %7.1f\n", best_reference.scale_us);
  std::printf("  skin       %7.1f  %7.1f  (ours: scale space and skin)\n", best_ours.skin_us,
              best_reference.skin_us);
  std::printf("  cells      %7.1f  %7.1f\n", best_ours.cells_us, best_reference.cells_us);
  std::printf("  kalman     %7.2f  %7.2f\n", best_ours.kalman_us, best_reference.kalman_us);
  std::printf("  total      %7.1f  %7.1f  speedup %.2f\n", best_ours.total(),
              best_reference.total(), speedup);
  std::printf("  whole tracker (integer path, with split, refinement, tracks): %.1f\n",
              best_tracker_us);
  return 0;
}

}  // namespace handgrid::cli
