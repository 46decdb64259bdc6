// Protocol limits from the Modbus Application Protocol v1.1b3, section 6: quantities and byte
// counts are checked (exception 03) before addresses (exception 02).
#include "drivers/modbus/request_check.hpp"

#include <array>

namespace handgrid::drivers::modbus {
namespace {

constexpr std::uint16_t kMaxReadRegisters = 125;
constexpr std::uint16_t kMaxWriteRegisters = 123;
constexpr std::uint16_t kMaxReadWriteWriteRegisters = 121;

std::uint16_t word_at(std::span<const std::uint8_t> pdu, std::size_t offset) {
  return static_cast<std::uint16_t>((pdu[offset] << 8) | pdu[offset + 1]);
}

bool fits(std::uint16_t address, std::uint16_t quantity, std::uint16_t table_size) {
  return static_cast<unsigned>(address) + quantity <= table_size;
}

CheckedRequest refuse(CheckedRequest request, Exception exception) {
  request.exception = exception;
  request.commands.clear();
  return request;
}

// Decodes `quantity` register values from `pdu` at `offset` into commands.
Exception decode_values(std::span<const std::uint8_t> pdu, std::size_t offset,
                        std::uint16_t address, std::uint16_t quantity,
                        std::vector<ControllerCommand>& commands) {
  std::array<std::uint16_t, kMaxWriteRegisters> values{};
  for (std::uint16_t i = 0; i < quantity; ++i) values[i] = word_at(pdu, offset + 2u * i);
  return decode_holding_write(address, std::span(values.data(), quantity), commands);
}

CheckedRequest check_read(CheckedRequest request, std::span<const std::uint8_t> pdu,
                          std::uint16_t table_size) {
  if (pdu.size() != 5) return refuse(std::move(request), Exception::illegal_data_value);
  const std::uint16_t address = word_at(pdu, 1), quantity = word_at(pdu, 3);
  if (quantity < 1 || quantity > kMaxReadRegisters) {
    return refuse(std::move(request), Exception::illegal_data_value);
  }
  if (!fits(address, quantity, table_size)) {
    return refuse(std::move(request), Exception::illegal_data_address);
  }
  return request;
}

CheckedRequest check_write_single(CheckedRequest request, std::span<const std::uint8_t> pdu) {
  if (pdu.size() != 5) return refuse(std::move(request), Exception::illegal_data_value);
  const Exception e = decode_values(pdu, 3, word_at(pdu, 1), 1, request.commands);
  return e == Exception::none ? request : refuse(std::move(request), e);
}

CheckedRequest check_write_multiple(CheckedRequest request, std::span<const std::uint8_t> pdu) {
  if (pdu.size() < 6) return refuse(std::move(request), Exception::illegal_data_value);
  const std::uint16_t address = word_at(pdu, 1), quantity = word_at(pdu, 3);
  const std::uint8_t byte_count = pdu[5];
  if (quantity < 1 || quantity > kMaxWriteRegisters || byte_count != 2 * quantity ||
      pdu.size() != 6u + byte_count) {
    return refuse(std::move(request), Exception::illegal_data_value);
  }
  if (!fits(address, quantity, holding::count)) {
    return refuse(std::move(request), Exception::illegal_data_address);
  }
  const Exception e = decode_values(pdu, 6, address, quantity, request.commands);
  return e == Exception::none ? request : refuse(std::move(request), e);
}

CheckedRequest check_read_write(CheckedRequest request, std::span<const std::uint8_t> pdu) {
  if (pdu.size() < 10) return refuse(std::move(request), Exception::illegal_data_value);
  const std::uint16_t read_address = word_at(pdu, 1), read_quantity = word_at(pdu, 3);
  const std::uint16_t write_address = word_at(pdu, 5), write_quantity = word_at(pdu, 7);
  const std::uint8_t byte_count = pdu[9];
  if (read_quantity < 1 || read_quantity > kMaxReadRegisters || write_quantity < 1 ||
      write_quantity > kMaxReadWriteWriteRegisters || byte_count != 2 * write_quantity ||
      pdu.size() != 10u + byte_count) {
    return refuse(std::move(request), Exception::illegal_data_value);
  }
  if (!fits(read_address, read_quantity, holding::count) ||
      !fits(write_address, write_quantity, holding::count)) {
    return refuse(std::move(request), Exception::illegal_data_address);
  }
  const Exception e = decode_values(pdu, 10, write_address, write_quantity, request.commands);
  return e == Exception::none ? request : refuse(std::move(request), e);
}

}  // namespace

CheckedRequest check_request(std::span<const std::uint8_t> pdu, bool may_write) {
  CheckedRequest request;
  if (pdu.empty()) return refuse(std::move(request), Exception::illegal_function);
  request.function = pdu[0];
  switch (request.function) {
    case function::read_holding_registers:
      return check_read(std::move(request), pdu, holding::count);
    case function::read_input_registers:
      return check_read(std::move(request), pdu, input::count);
    case function::write_single_register:
    case function::write_multiple_registers:
    case function::read_write_multiple_registers:
      request.writes = true;
      if (!may_write) return refuse(std::move(request), Exception::illegal_function);
      if (request.function == function::write_single_register) {
        return check_write_single(std::move(request), pdu);
      }
      if (request.function == function::write_multiple_registers) {
        return check_write_multiple(std::move(request), pdu);
      }
      return check_read_write(std::move(request), pdu);
    default:
      // Coils, discrete inputs, diagnostics and the rest are not part of this map.
      return refuse(std::move(request), Exception::illegal_function);
  }
}

}  // namespace handgrid::drivers::modbus
