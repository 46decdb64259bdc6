// libmodbus filters frames for other slave addresses and checks the CRC; a bad frame is
// counted and the line flushed, so the next request starts clean.
#include "drivers/modbus/rtu_endpoint.hpp"

#include "drivers/modbus/request_handler.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>

namespace handgrid::drivers::modbus {
namespace {

// How often the receive loop looks at the stop flag while the line is quiet.
constexpr std::uint32_t kReceiveSliceUs = 200'000;
constexpr auto kReopenPeriod = std::chrono::seconds(1);

}  // namespace

RtuEndpoint::RtuEndpoint(const RtuOptions& options, ServedState& served)
    : options_(options), served_(served) {}

RtuEndpoint::~RtuEndpoint() {
  stop();
  close_port();
}

void RtuEndpoint::open_port() {
  const std::string where = "Modbus RTU on " + options_.device;
  if (options_.slave_id < 1 || options_.slave_id > 247) {
    throw ModbusError(where + ": slave id " + std::to_string(options_.slave_id) +
                      " is outside 1..247 (set outputs.modbus.rtu.slave_id)");
  }
  ctx_ = modbus_new_rtu(options_.device.c_str(), options_.baud, static_cast<char>(options_.parity),
                        8, options_.stop_bits);
  if (ctx_ == nullptr) {
    throw ModbusError(where + ": libmodbus refused the line settings (" + modbus_strerror(errno) +
                      "; check baud, parity and stop_bits)");
  }
  modbus_set_slave(ctx_, options_.slave_id);
  if (modbus_connect(ctx_) != 0) {
    const std::string error = modbus_strerror(errno);
    close_port();
    throw ModbusError(where + ": cannot open the port: " + error +
                      " (check outputs.modbus.rtu.device, that the adapter is plugged in and "
                      "that the daemon's user is in the dialout group)");
  }
  if (options_.rs485 && modbus_rtu_set_serial_mode(ctx_, MODBUS_RTU_RS485) != 0) {
    const std::string error = modbus_strerror(errno);
    close_port();
    throw ModbusError(where + ": the UART driver does not support kernel RS-485 mode (" + error +
                      "); set outputs.modbus.rtu.rs485 to false when the transceiver switches "
                      "direction by itself");
  }
  modbus_set_indication_timeout(ctx_, 0, kReceiveSliceUs);
}

void RtuEndpoint::close_port() {
  if (ctx_ == nullptr) return;
  modbus_close(ctx_);
  modbus_free(ctx_);
  ctx_ = nullptr;
}

void RtuEndpoint::start() {
  open_port();
  stopping_ = false;
  thread_ = std::thread([this] { serve(); });
}

void RtuEndpoint::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  thread_.join();
}

void RtuEndpoint::serve() {
  RequestHandler handler(served_, 2);
  std::uint8_t frame[MODBUS_RTU_MAX_ADU_LENGTH];
  while (!stopping_) {
    if (ctx_ == nullptr) {
      std::this_thread::sleep_for(kReopenPeriod);
      try {
        open_port();
        served_.counters.rtu_port_failed = false;
      } catch (const ModbusError&) {
        continue;
      }
    }
    const int length = modbus_receive(ctx_, frame);
    if (length > 0) {
      handler.handle(ctx_, frame, length, options_.allow_writes, frame[0] == 0);
    } else if (length < 0 && errno == EMBBADCRC) {
      served_.counters.malformed_frames++;
      modbus_flush(ctx_);
    } else if (length < 0 && errno != ETIMEDOUT && errno != EINTR) {
      served_.counters.rtu_port_failed = true;
      close_port();
    }
  }
}

}  // namespace handgrid::drivers::modbus
