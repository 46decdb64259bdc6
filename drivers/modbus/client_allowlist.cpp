// Parsing is strict (four decimal octets, optional prefix length) so a typo in the
// configuration is rejected rather than silently allowing or refusing someone.
#include "drivers/modbus/client_allowlist.hpp"

#include <charconv>
#include <stdexcept>

namespace handgrid::drivers::modbus {
namespace {

// Reads a decimal number of at most `max` from the front of `text`, consuming it.
std::optional<unsigned> take_number(std::string_view& text, unsigned max) {
  unsigned value = 0;
  const auto* end = text.data() + text.size();
  const auto [next, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || next == text.data() || next - text.data() > 3 || value > max) {
    return std::nullopt;
  }
  text.remove_prefix(static_cast<std::size_t>(next - text.data()));
  return value;
}

}  // namespace

std::optional<AllowRule> parse_allow_rule(std::string_view text) {
  std::uint32_t address = 0;
  for (int octet = 0; octet < 4; ++octet) {
    if (octet > 0) {
      if (text.empty() || text.front() != '.') return std::nullopt;
      text.remove_prefix(1);
    }
    const auto value = take_number(text, 255);
    if (!value) return std::nullopt;
    address = (address << 8) | *value;
  }
  unsigned prefix = 32;
  if (!text.empty()) {
    if (text.front() != '/') return std::nullopt;
    text.remove_prefix(1);
    const auto value = take_number(text, 32);
    if (!value || !text.empty()) return std::nullopt;
    prefix = *value;
  }
  const std::uint32_t mask = prefix == 0 ? 0u : ~std::uint32_t{0} << (32 - prefix);
  return AllowRule{address & mask, mask};
}

ClientAllowlist::ClientAllowlist(const std::vector<std::string>& entries) {
  for (const auto& entry : entries) {
    const auto rule = parse_allow_rule(entry);
    if (!rule) {
      throw std::invalid_argument("'" + entry +
                                  "' is not an IPv4 address or network (expected e.g. "
                                  "192.168.1.20 or 192.168.1.0/24)");
    }
    rules_.push_back(*rule);
  }
}

bool ClientAllowlist::allows(std::uint32_t ipv4_host_order) const {
  for (const auto& rule : rules_) {
    if ((ipv4_host_order & rule.mask) == rule.network) return true;
  }
  return false;
}

}  // namespace handgrid::drivers::modbus
