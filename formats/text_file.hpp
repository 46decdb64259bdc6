// Whole text files in and checked text files out, with failures reported as FormatError on line 0.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace handgrid::formats {

// `expected` describes the file for the message, e.g. "a frames.csv with header frame,t_us".
std::string read_text_file(const std::filesystem::path& file, std::string_view expected);
// Creates or truncates `file` for writing.
std::ofstream create_text_file(const std::filesystem::path& file);
// Closes `out` and throws when anything written to it was lost.
void finish_text_file(std::ofstream& out, const std::filesystem::path& file);

}  // namespace handgrid::formats
