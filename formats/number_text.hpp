// Locale-independent number text for CSV and YAML fields: whole-field parsing and output that
// reads back to the same value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace handgrid::formats {

// The whole text must be the number: "12x", " 12", "1.0" and "" are rejected.
std::optional<std::int64_t> parse_integer(std::string_view text);
// Decimal or exponent notation; "nan", "inf", trailing garbage and out-of-range values are
// rejected.
std::optional<double> parse_finite_number(std::string_view text);
// Fixed-point with `decimals` digits after the point; a value that rounds to zero never shows a
// minus sign.
std::string format_fixed(double value, int decimals);
// Shortest text that reads back as exactly `value`.
std::string format_shortest(double value);

}  // namespace handgrid::formats
