// The table of subcommands, in the order `handgrid --help` lists them.
#include "cli/subcommand.hpp"

namespace handgrid::cli {

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> table = {
      {"simulate", "render a simulated two-camera recording of the tower task, with truth",
       run_simulate},
      {"simulate-trajectories",
       "write a labelled trajectory dataset of simulated subjects (for training)",
       run_simulate_trajectories},
      {"track", "run the hand tracker on a recording and write track.csv", run_track},
      {"evaluate-tracking", "tracking accuracy against a recording's truth", run_evaluate_tracking},
      {"skin-mask", "the skin segmentation of one still image, as a binary PNG", run_skin_mask},
      {"calibrate-skin", "learn the skin model from a recording with known hand positions",
       run_calibrate_skin},
      {"bench", "time the tracker stages against a plain OpenCV float reference", run_bench},
      {"train", "train the assembly-step recogniser on a labelled trajectory dataset", run_train},
      {"evaluate", "cross-validate the recogniser by subject: accuracy, confusion, plot",
       run_evaluate},
      {"evaluate-recording", "track and decode recordings and score the steps against their truth",
       run_evaluate_recording},
      {"decode", "decode both hands' assembly steps from track.csv with a trained model",
       run_decode},
      {"calibrate", "calibrate the cameras after mounting: intrinsics, extrinsics, check",
       run_calibrate},
      {"cams", "list the V4L2 cameras with their formats, sizes, rates and controls", run_cams},
  };
  return table;
}

}  // namespace handgrid::cli
