// Which Modbus TCP clients may write: IPv4 addresses ("192.168.1.20") and networks
// ("192.168.1.0/24"). Reads are always served; an empty list lets nobody write.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handgrid::drivers::modbus {

struct AllowRule {
  std::uint32_t network = 0;  // host byte order
  std::uint32_t mask = 0;
};

// nullopt when `text` is neither a dotted IPv4 address nor one with a /0../32 prefix length.
std::optional<AllowRule> parse_allow_rule(std::string_view text);

class ClientAllowlist {
 public:
  ClientAllowlist() = default;
  // Throws std::invalid_argument naming the first entry that does not parse.
  explicit ClientAllowlist(const std::vector<std::string>& entries);
  bool allows(std::uint32_t ipv4_host_order) const;

 private:
  std::vector<AllowRule> rules_;
};

}  // namespace handgrid::drivers::modbus
