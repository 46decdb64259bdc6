// FormatError's message: "FILE:LINE: problem", or "FILE: problem" for the file as a whole.
#include "formats/format_error.hpp"

namespace handgrid::formats {
namespace {

std::string describe(const std::filesystem::path& file, int line, const std::string& problem) {
  std::string text = file.string();
  if (line > 0) text += ":" + std::to_string(line);
  return text + ": " + problem;
}

}  // namespace

FormatError::FormatError(std::filesystem::path file, int line, const std::string& problem)
    : std::runtime_error(describe(file, line, problem)), file_(std::move(file)), line_(line) {}

}  // namespace handgrid::formats
