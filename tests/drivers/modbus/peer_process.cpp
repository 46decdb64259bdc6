// popen for the short-lived masters; fork and exec for socat, which runs for a whole test.
#include "peer_process.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <regex>
#include <stdexcept>

namespace handgrid::drivers::modbus::test {

CommandResult run_command(const std::string& command) {
  FILE* pipe = ::popen(("timeout 60 " + command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + command);
  CommandResult result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  while (!result.output.empty() && result.output.back() == '\n') result.output.pop_back();
  return result;
}

CommandResult run_pymodbus(const std::string& arguments) {
  return run_command(
      "/usr/bin/python3 " HANDGRID_SOURCE_DIR "/tests/drivers/modbus/modbus_peer.py " + arguments);
}

std::map<int, std::string> mbpoll_values(const std::string& output) {
  std::map<int, std::string> values;
  static const std::regex line(R"(\[(\d+)\]:\s+(\S+))");
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line);
       it != std::sregex_iterator(); ++it) {
    values[std::stoi((*it)[1])] = (*it)[2];
  }
  return values;
}

BackgroundProcess::BackgroundProcess(const std::string& command) {
  pid_ = ::fork();
  if (pid_ == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid_ < 0) throw std::runtime_error("cannot start " + command);
}

BackgroundProcess::~BackgroundProcess() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  ::waitpid(pid_, nullptr, 0);
}

}  // namespace handgrid::drivers::modbus::test
