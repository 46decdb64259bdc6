// Running the real Modbus masters (pymodbus, mbpoll) and socat from the tests.
#pragma once

#include <map>
#include <string>

namespace handgrid::drivers::modbus::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // standard output and error, trailing newline removed
};

// Runs a shell command with a generous time limit, so a hang fails the test instead of CI.
CommandResult run_command(const std::string& command);

// The pymodbus peer (modbus_peer.py) with the given arguments.
CommandResult run_pymodbus(const std::string& arguments);

// mbpoll's "[register]: value" lines as register number -> printed value.
std::map<int, std::string> mbpoll_values(const std::string& output);

// A background process (socat) stopped with SIGTERM when destroyed.
class BackgroundProcess {
 public:
  explicit BackgroundProcess(const std::string& command);
  ~BackgroundProcess();
  BackgroundProcess(const BackgroundProcess&) = delete;
  BackgroundProcess& operator=(const BackgroundProcess&) = delete;

 private:
  int pid_ = -1;
};

}  // namespace handgrid::drivers::modbus::test
