// Numbers are parsed from the scalar text with the same rules as the CSV files rather than with
// yaml-cpp's stream conversions, so that "60x" or ".nan" is rejected with one kind of message.
#include "formats/yaml_fields.hpp"

#include "formats/format_error.hpp"
#include "formats/number_text.hpp"
#include "formats/text_file.hpp"

#include <limits>

namespace handgrid::formats {

int yaml_line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

YamlMap YamlMap::load(const std::filesystem::path& file, std::string_view expected) {
  const std::string text = read_text_file(file, expected);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw FormatError(
        file, error.mark.is_null() ? 0 : error.mark.line + 1,
        "YAML syntax error: " + error.msg + " (expected " + std::string(expected) + ")");
  }
  if (!root.IsMap()) {
    throw FormatError(file, 0, "is not a YAML mapping (expected " + std::string(expected) + ")");
  }
  return YamlMap(root, file, 0);
}

YamlMap::YamlMap(const YAML::Node& node, std::filesystem::path file, std::string_view what,
                 std::string_view expected)
    : node_(node), file_(std::move(file)), missing_key_line_(yaml_line(node)) {
  if (!node_.IsMap()) {
    fail(node_, std::string(what) + " is not a mapping (expected " + std::string(expected) + ")");
  }
}

YamlMap::YamlMap(YAML::Node node, std::filesystem::path file, int missing_key_line)
    : node_(std::move(node)), file_(std::move(file)), missing_key_line_(missing_key_line) {}

bool YamlMap::has(const std::string& key) const {
  const YAML::Node value = node_[key];
  return value.IsDefined() && !value.IsNull();
}

YAML::Node YamlMap::required(const std::string& key, std::string_view expected) const {
  if (!has(key)) {
    throw FormatError(file_, missing_key_line_,
                      "missing key " + key + " (expected " + std::string(expected) + ")");
  }
  return node_[key];
}

std::string YamlMap::text(const std::string& key, std::string_view expected) const {
  return yaml_scalar(required(key, expected), key, file_, expected);
}

int YamlMap::positive_integer(const std::string& key, std::string_view expected) const {
  const YAML::Node value = required(key, expected);
  const std::string text = yaml_scalar(value, key, file_, expected);
  const std::optional<std::int64_t> number = parse_integer(text);
  if (!number || *number <= 0 || *number > std::numeric_limits<int>::max()) {
    fail(value, key + " '" + text + "' is not a positive integer (expected " +
                    std::string(expected) + ")");
  }
  return static_cast<int>(*number);
}

void YamlMap::fail(const YAML::Node& node, const std::string& problem) const {
  throw FormatError(file_, yaml_line(node), problem);
}

std::string yaml_scalar(const YAML::Node& node, std::string_view what,
                        const std::filesystem::path& file, std::string_view expected) {
  if (!node.IsScalar()) {
    throw FormatError(
        file, yaml_line(node),
        std::string(what) + " is not a single value (expected " + std::string(expected) + ")");
  }
  return node.Scalar();
}

double yaml_finite_number(const YAML::Node& node, std::string_view what,
                          const std::filesystem::path& file, std::string_view expected) {
  const std::string text = yaml_scalar(node, what, file, expected);
  const std::optional<double> number = parse_finite_number(text);
  if (!number) {
    throw FormatError(file, yaml_line(node),
                      std::string(what) + " '" + text + "' is not a finite number (expected " +
                          std::string(expected) + ")");
  }
  return *number;
}

}  // namespace handgrid::formats
