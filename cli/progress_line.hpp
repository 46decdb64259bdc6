// A progress line for long jobs: rewritten in place on a terminal, every tenth on a log.
#pragma once

#include <chrono>
#include <string>

namespace handgrid::cli {

class ProgressLine {
 public:
  ProgressLine(std::string task, long long total);
  void update(long long done);
  void finish();

 private:
  std::string task_;
  long long total_;
  bool terminal_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace handgrid::cli
