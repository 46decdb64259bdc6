// A classic CAN data frame as the codec and the buses pass it around: an 11-bit identifier and
// up to 8 payload bytes.
#pragma once

#include <array>
#include <cstdint>

namespace handgrid::drivers {

inline constexpr std::uint32_t kCanStandardIdMask = 0x7FF;

struct CanFrame {
  std::uint32_t id = 0;   // 11-bit standard identifier
  std::uint8_t size = 0;  // payload bytes (DLC), 0..8
  std::array<std::uint8_t, 8> data{};

  friend bool operator==(const CanFrame&, const CanFrame&) = default;
};

}  // namespace handgrid::drivers
