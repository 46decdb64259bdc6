// Runs one of our programs (or any shell command) the way a user at a terminal does, for the
// tests that check exit codes and messages.
#pragma once

#include <string>

namespace handgrid::test {

struct ProgramRun {
  int exit_code = -1;  // -1 when the command could not be started or was killed by a signal
  std::string output;  // stdout and stderr together, in the order written
};

// `command` is a /bin/sh command line; its stderr is folded into its stdout.
ProgramRun run_program(const std::string& command);

}  // namespace handgrid::test
