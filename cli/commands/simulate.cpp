// handgrid simulate: renders a handgrid-recording/1 of a simulated worker building towers, with
// truth.csv, as the two cameras of the workbench would record it.
#include "base/command_line.hpp"
#include "cli/progress_line.hpp"
#include "cli/subcommand.hpp"
#include "formats/recording.hpp"
#include "simulator/motion/subject_style.hpp"
#include "simulator/motion/worker_motion.hpp"
#include "simulator/render/camera_rig.hpp"
#include "simulator/render/renderer.hpp"

#include <algorithm>
#include <future>
#include <iostream>
#include <thread>

namespace handgrid::cli {
namespace {

formats::TruthRow truth_of(const sim::WorkerFrame& frame, std::int64_t index) {
  formats::TruthRow row;
  row.frame = index;
  row.t_us = frame.t_us;
  if (frame.left.present) row.left_m = frame.left.palm_m;
  if (frame.right.present) row.right_m = frame.right.palm_m;
  row.left_action = frame.left_action;
  row.right_action = frame.right_action;
  return row;
}

}  // namespace

int run_simulate(const Arguments& args) {
  CommandLine cli("handgrid simulate",
                  "Renders a simulated two-camera recording (handgrid-recording/1) of a worker\n"
                  "building towers at the JAHIR workbench, with the true palm centres and actions\n"
                  "in truth.csv. The same seed and options always give the same recording.");
  cli.option("out", "DIR", "recording folder to create (must be absent or empty)", std::nullopt,
             true)
      .option("seconds", "S", "length of the recording", "20")
      .option("seed", "N", "seed of the worker's motion, appearance and sensor noise", "1")
      .option("subject", "N", "simulated subject whose habits the worker has (1-based)", "1")
      .option("fps", "F", "frame-pair rate", "60")
      .option("rig", "K", "camera layout: 0 the paper's front + side set-up, 1-4 variants", "0")
      .option("skin-tone", "T", "Fitzpatrick type 1 (lightest) to 6 (darkest); 0 picks by seed",
              "0")
      .option("sleeves", "S", "long or short sleeves; default picks by seed", "auto")
      .flag("no-motion-blur", "render every frame at one instant")
      .flag("jpeg", "store JPEG images, as a recording from MJPEG cameras would");
  if (!cli.parse(args)) return 0;

  const double seconds = cli.get_double("seconds", 0.02, 3600);
  const auto seed = static_cast<std::uint64_t>(cli.get_int("seed", 0, 1LL << 62));
  const int subject = static_cast<int>(cli.get_int("subject", 1, 1000));
  const int fps = static_cast<int>(cli.get_int("fps", 1, 240));
  const int rig_index = static_cast<int>(cli.get_int("rig", 0, sim::rig_variant_count() - 1));
  const int tone = static_cast<int>(cli.get_int("skin-tone", 0, 6));
  const std::string sleeves = cli.get("sleeves");
  if (sleeves != "auto" && sleeves != "long" && sleeves != "short") {
    throw UsageError("handgrid simulate: --sleeves '" + sleeves + "' is not long, short or auto");
  }

  const sim::WorkbenchLayout layout;
  const RigCalibration rig = sim::make_rig(sim::rig_variant(rig_index));
  sim::RenderOptions render_options = sim::render_options_for_recording(seed);
  if (tone > 0) render_options.skin_tone = sim::kAllSkinTones[tone - 1];
  if (sleeves != "auto") {
    render_options.sleeves =
        sleeves == "long" ? sim::SleeveLength::long_sleeves : sim::SleeveLength::short_sleeves;
  }
  render_options.motion_blur = !cli.get_flag("no-motion-blur");

  const std::vector<sim::WorkerFrame> frames =
      sim::simulate_worker_for(layout, sim::sample_subject(seed, subject), seconds, fps, seed);
  const sim::WorkbenchRenderer renderer(rig, layout, render_options);

  formats::RecordingInfo info;
  info.fps = fps;
  info.width = rig.image_width;
  info.height = rig.image_height;
  info.truth = "truth.csv";
  formats::RecordingWriter writer(
      cli.get("out"), info, rig,
      cli.get_flag("jpeg") ? formats::ImageEncoding::jpeg : formats::ImageEncoding::png);

  std::cerr << "handgrid simulate: " << frames.size() << " frame pairs, subject " << subject
            << ", skin " << sim::skin_tone_name(render_options.skin_tone) << ", rig " << rig_index
            << "\n";
  // Frames render independently, so a batch of them renders on all cores; they are written in
  // order afterwards.
  const std::size_t workers = std::max(1u, std::thread::hardware_concurrency());
  ProgressLine progress("handgrid simulate: rendering", static_cast<long long>(frames.size()));
  for (std::size_t begin = 0; begin < frames.size(); begin += workers) {
    const std::size_t end = std::min(frames.size(), begin + workers);
    std::vector<std::future<std::vector<sim::RenderedView>>> batch;
    for (std::size_t i = begin; i < end; ++i) {
      batch.push_back(std::async(std::launch::async, [&, i] {
        return renderer.render(frames[i], i > 0 ? &frames[i - 1] : nullptr,
                               static_cast<std::int64_t>(i));
      }));
    }
    for (std::size_t i = begin; i < end; ++i) {
      std::vector<sim::RenderedView> views = batch[i - begin].get();
      std::vector<cv::Mat> images;
      for (auto& view : views) images.push_back(view.bgr);
      writer.write_frame(frames[i].t_us, images);
      writer.write_truth(truth_of(frames[i], static_cast<std::int64_t>(i)));
    }
    progress.update(static_cast<long long>(end));
  }
  progress.finish();
  std::cout << "handgrid simulate: wrote " << writer.frames_written() << " frame pairs to "
            << cli.get("out") << "\n";
  return 0;
}

}  // namespace handgrid::cli
