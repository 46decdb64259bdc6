// handgrid simulate-trajectories: a labelled trajectory dataset (handgrid-trajectories/1) of
// simulated subjects, like the paper's 25-subject reference experiment.
#include "base/command_line.hpp"
#include "cli/progress_line.hpp"
#include "cli/subcommand.hpp"
#include "simulator/motion/trajectory_dataset_writer.hpp"

#include <iostream>

namespace handgrid::cli {

int run_simulate_trajectories(const Arguments& args) {
  CommandLine cli("handgrid simulate-trajectories",
                  "Writes a labelled trajectory dataset (handgrid-trajectories/1): one CSV per\n"
                  "subject and tower with both palms at 60 Hz, tracker-like noise and the true\n"
                  "action labels, plus dataset.yaml with the table zones. Deterministic per seed.");
  cli.option("out", "DIR", "dataset folder to create", std::nullopt, true)
      .option("subjects", "N", "number of simulated subjects", "25")
      .option("towers", "N", "towers each subject builds", "6")
      .option("seed", "N", "seed of the subjects' habits and motions", "1");
  if (!cli.parse(args)) return 0;
  const int subjects = static_cast<int>(cli.get_int("subjects", 1, 1000));
  const int towers = static_cast<int>(cli.get_int("towers", 1, 100));
  const auto seed = static_cast<std::uint64_t>(cli.get_int("seed", 0, 1LL << 62));

  ProgressLine progress("handgrid simulate-trajectories",
                        static_cast<long long>(subjects) * towers);
  sim::write_trajectory_dataset(cli.get("out"), subjects, towers, seed,
                                [&](int done, int) { progress.update(done); });
  progress.finish();
  std::cout << "handgrid simulate-trajectories: wrote " << subjects * towers << " sequences of "
            << subjects << " subjects to " << cli.get("out") << "\n";
  return 0;
}

}  // namespace handgrid::cli
