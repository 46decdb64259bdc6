// The `handgrid` tool's subcommands: each is a function from its arguments to an exit code.
#pragma once

#include <string>
#include <vector>

namespace handgrid::cli {

using Arguments = std::vector<std::string>;

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const Arguments& args);
};

const std::vector<Subcommand>& subcommands();

int run_simulate(const Arguments& args);
int run_simulate_trajectories(const Arguments& args);
int run_track(const Arguments& args);
int run_evaluate_tracking(const Arguments& args);
int run_skin_mask(const Arguments& args);
int run_calibrate_skin(const Arguments& args);
int run_bench(const Arguments& args);
int run_train(const Arguments& args);
int run_evaluate(const Arguments& args);
int run_evaluate_recording(const Arguments& args);
int run_decode(const Arguments& args);
int run_calibrate(const Arguments& args);
int run_calibrate_intrinsics(const Arguments& args);
int run_calibrate_extrinsics(const Arguments& args);
int run_calibrate_check(const Arguments& args);
int run_calibrate_simulate(const Arguments& args);
int run_cams(const Arguments& args);

}  // namespace handgrid::cli
