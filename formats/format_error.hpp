// The one error type every reader throws: names the file, the line and what was expected.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace handgrid::formats {

class FormatError : public std::runtime_error {
 public:
  // line 0 means the problem is with the file as a whole (missing, unreadable, empty).
  FormatError(std::filesystem::path file, int line, const std::string& problem);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::filesystem::path file_;
  int line_;
};

}  // namespace handgrid::formats
