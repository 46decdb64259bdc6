// The server: the shared published state and whichever endpoints the options enable.
#include "drivers/modbus/modbus_server.hpp"

#include "drivers/modbus/rtu_endpoint.hpp"
#include "drivers/modbus/tcp_endpoint.hpp"

#include <memory>

namespace handgrid::drivers::modbus {
namespace {

class LibmodbusServer final : public ModbusServer {
 public:
  LibmodbusServer(const ServerOptions& options, ControllerCommandSink& commands)
      : served_(options.heartbeat_timeout_us, commands) {
    if (options.tcp.enabled) tcp_ = std::make_unique<TcpEndpoint>(options.tcp, served_);
    if (options.rtu.enabled) rtu_ = std::make_unique<RtuEndpoint>(options.rtu, served_);
  }
  ~LibmodbusServer() override { stop(); }

  void start() override {
    if (tcp_) tcp_->start();
    try {
      if (rtu_) rtu_->start();
    } catch (...) {
      stop();
      throw;
    }
  }
  void stop() override {
    if (tcp_) tcp_->stop();
    if (rtu_) rtu_->stop();
  }
  void publish(const ApplianceState& state) override { served_.publish(state); }
  bool heartbeat_lost() const override { return served_.heartbeat_lost(monotonic_now_us()); }
  ServerCounters counters() const override {
    const auto& c = served_.counters;
    return {
        c.requests,         c.exceptions,          c.refused_writes,   c.clients_accepted,
        c.clients_rejected, c.clients_idle_closed, c.malformed_frames, c.rtu_port_failed.load()};
  }
  std::uint16_t tcp_port() const override { return tcp_ ? tcp_->port() : 0; }

 private:
  ServedState served_;
  std::unique_ptr<TcpEndpoint> tcp_;
  std::unique_ptr<RtuEndpoint> rtu_;
};

}  // namespace

std::unique_ptr<ModbusServer> make_modbus_server(const ServerOptions& options,
                                                 ControllerCommandSink& commands) {
  return std::make_unique<LibmodbusServer>(options, commands);
}

}  // namespace handgrid::drivers::modbus
