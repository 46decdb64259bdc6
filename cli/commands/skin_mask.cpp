// handgrid skin-mask: the skin model's segmentation of one still image, as a binary PNG,
// for checking the model on a snapshot of the integrator's own cameras.
#include "base/command_line.hpp"
#include "cli/commands/recording_tracking.hpp"
#include "cli/subcommand.hpp"

#include <opencv2/imgcodecs.hpp>

#include <iostream>

namespace handgrid::cli {

int run_skin_mask(const Arguments& args) {
  CommandLine cli("handgrid skin-mask",
                  "Segments skin in one image (any format OpenCV reads) with the tracker's skin\n"
                  "model and threshold, at full resolution, and writes a binary PNG: 255 where\n"
                  "the pixel is skin, 0 elsewhere.");
  cli.positional("IMAGE", "image to segment")
      .option("out", "MASK.png", "mask to write", std::nullopt, true)
      .option("config", "FILE",
              "handgridd configuration whose tracker.skin_threshold and skin_model to use");
  add_skin_model_option(cli);
  if (!cli.parse(args)) return 0;

  const cv::Mat bgr = cv::imread(cli.get("IMAGE"), cv::IMREAD_COLOR);
  if (bgr.empty()) throw UsageError("handgrid skin-mask: cannot read image " + cli.get("IMAGE"));
  const tracker::TrackerConfig config =
      tracker_config_for(cli.has("config") ? cli.get("config") : std::string());
  const cv::Mat mask = skin_model_for(cli).skin_mask(bgr, config.skin_threshold);
  if (!cv::imwrite(cli.get("out"), mask)) {
    throw std::runtime_error("handgrid skin-mask: cannot write " + cli.get("out"));
  }
  std::cout << "handgrid skin-mask: " << cv::countNonZero(mask) << " of " << mask.total()
            << " pixels are skin, wrote " << cli.get("out") << "\n";
  return 0;
}

}  // namespace handgrid::cli
