// Reading yaml-cpp documents with FormatError messages that carry the offending node's line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace handgrid::formats {

// 1-based line of a node, 0 when the node has no position (a key that is absent).
int yaml_line(const YAML::Node& node);

// A YAML mapping together with the file it came from.
class YamlMap {
 public:
  // The document root; `expected` describes the file, e.g. "a handgrid-recording/1 recording.yaml".
  static YamlMap load(const std::filesystem::path& file, std::string_view expected);
  // A nested mapping; `what` names it in messages, e.g. "zone".
  YamlMap(const YAML::Node& node, std::filesystem::path file, std::string_view what,
          std::string_view expected);

  const std::filesystem::path& file() const { return file_; }
  bool has(const std::string& key) const;
  // A missing key is reported on the mapping's line, or line 0 for the document root.
  YAML::Node required(const std::string& key, std::string_view expected) const;
  std::string text(const std::string& key, std::string_view expected) const;
  int positive_integer(const std::string& key, std::string_view expected) const;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const;

 private:
  YamlMap(YAML::Node node, std::filesystem::path file, int missing_key_line);

  YAML::Node node_;
  std::filesystem::path file_;
  int missing_key_line_ = 0;
};

// A scalar's text; `what` names the value in messages.
std::string yaml_scalar(const YAML::Node& node, std::string_view what,
                        const std::filesystem::path& file, std::string_view expected);
double yaml_finite_number(const YAML::Node& node, std::string_view what,
                          const std::filesystem::path& file, std::string_view expected);

}  // namespace handgrid::formats
