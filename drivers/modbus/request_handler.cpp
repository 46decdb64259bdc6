// libmodbus builds the replies (headers, transaction ids, CRC); the checks before it make sure
// it only sees requests that fit the map, whatever a client sends.
#include "drivers/modbus/request_handler.hpp"

#include "drivers/modbus/request_check.hpp"

#include <algorithm>
#include <new>
#include <span>

namespace handgrid::drivers::modbus {

RequestHandler::RequestHandler(ServedState& served, int checksum_length)
    : served_(served),
      checksum_length_(checksum_length),
      mapping_(modbus_mapping_new_start_address(0, 0, 0, 0, 0, holding::count, 0, input::count)) {
  if (mapping_ == nullptr) throw std::bad_alloc();
}

RequestHandler::~RequestHandler() { modbus_mapping_free(mapping_); }

bool RequestHandler::handle(modbus_t* ctx, const std::uint8_t* adu, int adu_length, bool may_write,
                            bool broadcast) {
  const int header_length = modbus_get_header_length(ctx);
  const int pdu_length = adu_length - header_length - checksum_length_;
  if (pdu_length < 1) {
    served_.counters.malformed_frames++;
    return true;
  }
  const CheckedRequest request = check_request(
      std::span(adu + header_length, static_cast<std::size_t>(pdu_length)), may_write);
  if (request.exception != Exception::none) {
    served_.counters.exceptions++;
    if (request.writes && !may_write) served_.counters.refused_writes++;
    if (broadcast) return true;
    return modbus_reply_exception(ctx, adu, static_cast<unsigned>(request.exception)) >= 0;
  }
  const std::int64_t now_us = monotonic_now_us();
  const ServedView view = served_.view(now_us);
  const InputRegisters inputs = encode_input_registers(view.state, view.heartbeat_echo);
  const HoldingRegisters holdings = holding_registers_from(view.state, view.heartbeat_echo);
  std::copy(inputs.begin(), inputs.end(), mapping_->tab_input_registers);
  std::copy(holdings.begin(), holdings.end(), mapping_->tab_registers);
  const int sent = modbus_reply(ctx, adu, adu_length, mapping_);
  served_.counters.requests++;
  if (request.writes) served_.deliver(request.commands, now_us);
  return broadcast || sent >= 0;
}

}  // namespace handgrid::drivers::modbus
