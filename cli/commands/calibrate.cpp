// handgrid calibrate: the calibration steps after mounting, one subcommand each.
#include "base/command_line.hpp"
#include "cli/subcommand.hpp"

#include <iostream>

namespace handgrid::cli {

namespace {

struct Step {
  const char* name;
  const char* summary;
  int (*run)(const Arguments& args);
};

const Step kSteps[] = {
    {"intrinsics", "one camera's lens from a folder of board views, with a verdict",
     run_calibrate_intrinsics},
    {"extrinsics", "both cameras' poses in the desk frame from the board on the desk",
     run_calibrate_extrinsics},
    {"check", "aiming check: volume and zones seen, annotated snapshots, moved cameras",
     run_calibrate_check},
    {"simulate", "render board views of the simulated workbench with the true calibration",
     run_calibrate_simulate},
};

std::string usage() {
  std::string text =
      "Usage: handgrid calibrate STEP [options]   (handgrid calibrate STEP --help)\n\n"
      "Calibrates the two cameras after mounting, in this order (docs/installation.md):\n";
  for (const Step& step : kSteps) {
    text += "  " + std::string(step.name) + std::string(12 - std::string(step.name).size(), ' ') +
            step.summary + "\n";
  }
  return text;
}

}  // namespace

int run_calibrate(const Arguments& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage();
    return args.empty() ? 2 : 0;
  }
  for (const Step& step : kSteps) {
    if (args[0] == step.name) return step.run(Arguments(args.begin() + 1, args.end()));
  }
  throw UsageError("handgrid calibrate: unknown step " + args[0] + "\n" + usage());
}

}  // namespace handgrid::cli
