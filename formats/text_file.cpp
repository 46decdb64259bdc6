// Distinguishes a missing file from an unreadable one so that the message says which it is.
#include "formats/text_file.hpp"

#include "formats/format_error.hpp"

#include <iterator>
#include <system_error>

namespace handgrid::formats {

std::string read_text_file(const std::filesystem::path& file, std::string_view expected) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) {
    throw FormatError(file, 0, "does not exist (expected " + std::string(expected) + ")");
  }
  if (std::filesystem::is_directory(file, error)) {
    throw FormatError(file, 0, "is a directory (expected " + std::string(expected) + ")");
  }
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) {
    throw FormatError(file, 0, "cannot be read (expected " + std::string(expected) + ")");
  }
  return text;
}

std::ofstream create_text_file(const std::filesystem::path& file) {
  // Binary mode: the formats use '\n' line ends on every platform.
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw FormatError(file, 0, "cannot be created (expected a writable path)");
  return out;
}

void finish_text_file(std::ofstream& out, const std::filesystem::path& file) {
  out.close();
  if (!out) throw FormatError(file, 0, "could not be written completely (expected free space)");
}

}  // namespace handgrid::formats
