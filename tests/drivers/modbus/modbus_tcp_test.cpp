// The Modbus TCP server on loopback against real masters (pymodbus, mbpoll) and hand-made
// frames: register contents, writes and their refusal, exceptions, several clients at once,
// idle and half-sent clients, the heartbeat.
#include "drivers/modbus/modbus_server.hpp"

#include "known_state.hpp"
#include "peer_process.hpp"
#include "recording_sink.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <sstream>
#include <thread>
#include <vector>

namespace handgrid::drivers::modbus {
namespace {

using test::mbpoll_values;
using test::run_command;
using test::run_pymodbus;
using Bytes = std::vector<std::uint8_t>;

std::string known_registers_text(std::uint16_t first, std::uint16_t count) {
  std::ostringstream out;
  for (std::uint16_t a = first; a < first + count; ++a) {
    const auto it = known_input_registers().find(a);
    out << (a > first ? " " : "") << (it == known_input_registers().end() ? 0 : it->second);
  }
  return out.str();
}

// A raw TCP connection to the server, for frames no well-behaved master sends.
class RawClient {
 public:
  explicit RawClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  }
  ~RawClient() { ::close(fd_); }
  bool connected() const { return connected_; }
  void send(const Bytes& bytes) {
    ASSERT_EQ(::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(bytes.size()));
  }
  // Reads `count` bytes; fewer when the server closes first or nothing comes for 20 s.
  Bytes receive(std::size_t count) {
    Bytes bytes;
    while (bytes.size() < count) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20'000) <= 0) break;
      std::uint8_t buffer[300];
      const ssize_t got = ::recv(fd_, buffer, count - bytes.size(), 0);
      if (got <= 0) break;
      bytes.insert(bytes.end(), buffer, buffer + got);
    }
    return bytes;
  }
  // True when the server closed the connection within 20 s (a reset when it closed with our
  // bytes unread).
  bool closed_by_server() {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 20'000) <= 0) return false;
    std::uint8_t byte;
    const ssize_t got = ::recv(fd_, &byte, 1, 0);
    return got == 0 || (got < 0 && errno == ECONNRESET);
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

class ModbusTcp : public ::testing::Test {
 protected:
  void start(TcpOptions tcp, std::int64_t heartbeat_timeout_us = 0) {
    ServerOptions options;
    options.tcp = std::move(tcp);
    options.tcp.enabled = true;
    options.tcp.address = "127.0.0.1";
    options.tcp.port = 0;  // a free port, never 502
    options.heartbeat_timeout_us = heartbeat_timeout_us;
    server_ = make_modbus_server(options, sink_);
    server_->publish(known_state());
    server_->start();
    port_ = std::to_string(server_->tcp_port());
  }
  TcpOptions writers(std::vector<std::string> allowlist) {
    TcpOptions tcp;
    tcp.write_allowlist = std::move(allowlist);
    return tcp;
  }
  std::string pymodbus(const std::string& op) {
    const auto result = run_pymodbus("tcp " + port_ + " " + op);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return result.output;
  }
  // mbpoll reading input registers once, with 1-based register numbers as it prints them.
  std::map<int, std::string> mbpoll(const std::string& options) {
    const auto result =
        run_command("mbpoll -m tcp -a 1 -1 -o 5 -p " + port_ + " " + options + " 127.0.0.1");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return mbpoll_values(result.output);
  }

  test::RecordingSink sink_;
  std::unique_ptr<ModbusServer> server_;
  std::string port_;
};

TEST_F(ModbusTcp, PymodbusReadsEveryInputRegisterAsPublished) {
  start(writers({"127.0.0.1"}));
  ASSERT_EQ(pymodbus("write 0 77"), "ok");  // the heartbeat the known registers echo
  ASSERT_EQ(sink_.wait_for(1).size(), 1u);
  EXPECT_EQ(pymodbus("read-input 0 60"), known_registers_text(0, 60));
}

TEST_F(ModbusTcp, MbpollReadsRegistersWithOneBasedNumbersAndFloatsHighWordFirst) {
  start(writers({}));
  const auto left = mbpoll("-t 3 -r 17 -c 4");  // PDU 16..19: the left hand's flags and position
  EXPECT_EQ(left.at(17), "3");
  EXPECT_EQ(left.at(18), "813");
  EXPECT_EQ(left.at(19), "65486");  // mbpoll prints registers unsigned: -50 as int16
  EXPECT_EQ(left.at(20), "123");
  const auto floats = mbpoll("-t 3:float -B -r 49 -c 3");
  EXPECT_EQ(floats.at(49), "0.8125");
  EXPECT_EQ(floats.at(51), "-0.05");
  EXPECT_EQ(floats.at(53), "0.1234");
  const auto counter = mbpoll("-t 3:int -B -r 3 -c 1");
  EXPECT_EQ(counter.at(3), "70000");
}

TEST_F(ModbusTcp, WritesBecomeCommandsAndHoldingRegistersReadTheState) {
  start(writers({"127.0.0.0/8"}));
  EXPECT_EQ(pymodbus("write 0 9 0 1 3"), "ok");
  const auto commands = sink_.wait_for(4);
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[0].kind, ControllerCommand::Kind::heartbeat);
  EXPECT_EQ(commands[0].value, 9u);
  EXPECT_EQ(commands[1].kind, ControllerCommand::Kind::set_tracking);
  EXPECT_EQ(commands[1].value, 0u);
  EXPECT_EQ(commands[2].kind, ControllerCommand::Kind::reset_steps);
  EXPECT_EQ(commands[3].kind, ControllerCommand::Kind::select_task_model);
  EXPECT_EQ(commands[3].value, 3u);
  // Nobody applied them: tracking still enabled, task model 2, reset reads 0.
  EXPECT_EQ(pymodbus("read-holding 0 4"), "9 1 0 2");
  const auto written =
      run_command("mbpoll -m tcp -a 1 -1 -o 5 -t 4 -r 1 -p " + port_ + " 127.0.0.1 12");
  EXPECT_EQ(written.exit_code, 0) << written.output;
  ASSERT_EQ(sink_.wait_for(5).size(), 5u);
  EXPECT_EQ(sink_.commands()[4].value, 12u);
}

TEST_F(ModbusTcp, WritesFromAnAddressNotAllowedAreRefusedAndReadsStillServed) {
  start(writers({"10.9.9.9", "192.168.0.0/16"}));
  EXPECT_EQ(pymodbus("write 1 0"), "exception 1");
  EXPECT_EQ(pymodbus("write 0 1 1"), "exception 1");
  EXPECT_EQ(pymodbus("read-input 16 4"), known_registers_text(16, 4));
  EXPECT_TRUE(sink_.commands().empty());
  EXPECT_EQ(server_->counters().refused_writes, 2u);
}

TEST_F(ModbusTcp, IllegalAddressesAndValuesGetTheirExceptionCodes) {
  start(writers({"127.0.0.1"}));
  EXPECT_EQ(pymodbus("read-input 58 3"), "exception 2");
  EXPECT_EQ(pymodbus("read-input 60 1"), "exception 2");
  EXPECT_EQ(pymodbus("read-holding 0 5"), "exception 2");
  EXPECT_EQ(pymodbus("write 4 1"), "exception 2");
  EXPECT_EQ(pymodbus("write 1 2"), "exception 3");
  EXPECT_EQ(pymodbus("read-input 0 126"), "exception 3");
  EXPECT_TRUE(sink_.commands().empty());
}

TEST_F(ModbusTcp, MalformedFramesGetExceptionsOrACloseNeverAHang) {
  start(writers({"127.0.0.1"}));
  RawClient raw(server_->tcp_port());
  ASSERT_TRUE(raw.connected());
  // Read 126 input registers: over the limit of 125.
  raw.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x00, 0x00, 0x7E});
  EXPECT_EQ(raw.receive(9), (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x03, 0x01, 0x84, 0x03}));
  // Write multiple: 2 registers announced, byte count 4, only 2 data bytes.
  raw.send(
      {0x00, 0x02, 0x00, 0x00, 0x00, 0x09, 0x01, 0x10, 0x00, 0x00, 0x00, 0x02, 0x04, 0x00, 0x01});
  EXPECT_EQ(raw.receive(9), (Bytes{0x00, 0x02, 0x00, 0x00, 0x00, 0x03, 0x01, 0x90, 0x03}));
  // Read device identification (0x2B): not in this map.
  raw.send({0x00, 0x03, 0x00, 0x00, 0x00, 0x05, 0x01, 0x2B, 0x0E, 0x01, 0x00});
  EXPECT_EQ(raw.receive(9), (Bytes{0x00, 0x03, 0x00, 0x00, 0x00, 0x03, 0x01, 0xAB, 0x01}));
  // The connection still serves: read the frame rate (PDU 4) and the task model.
  raw.send({0x00, 0x04, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x04, 0x00, 0x02});
  EXPECT_EQ(raw.receive(13),
            (Bytes{0x00, 0x04, 0x00, 0x00, 0x00, 0x07, 0x01, 0x04, 0x04, 0x17, 0x6A, 0x00, 0x02}));
  // A header with protocol id 1 cannot be resynchronised: the server closes the connection.
  raw.send({0x00, 0x05, 0x00, 0x01, 0x00, 0x06, 0x01, 0x04, 0x00, 0x00, 0x00, 0x01});
  EXPECT_TRUE(raw.closed_by_server());
  RawClient zero_length(server_->tcp_port());
  zero_length.send({0x00, 0x06, 0x00, 0x00, 0x00, 0x00, 0x01});
  EXPECT_TRUE(zero_length.closed_by_server());
  EXPECT_EQ(server_->counters().malformed_frames, 2u);
  EXPECT_EQ(pymodbus("read-input 4 2"), known_registers_text(4, 2));
}

TEST_F(ModbusTcp, SilentAndHalfSentClientsDoNotBlockTheOthers) {
  TcpOptions tcp = writers({});
  tcp.idle_timeout_us = 600'000'000;  // they stay connected for the whole test
  start(tcp);
  RawClient silent(server_->tcp_port());
  RawClient half(server_->tcp_port());
  ASSERT_TRUE(silent.connected() && half.connected());
  const Bytes read_status = {0x12, 0x34, 0x00, 0x00, 0x00, 0x06,
                             0x01, 0x04, 0x00, 0x00, 0x00, 0x02};
  half.send(Bytes(read_status.begin(), read_status.begin() + 9));
  EXPECT_EQ(pymodbus("concurrent 3 5"), "ok");
  EXPECT_EQ(mbpoll("-t 3 -r 1 -c 2").at(2), "18");
  // The half-sent request completes where it stopped.
  half.send(Bytes(read_status.begin() + 9, read_status.end()));
  EXPECT_EQ(half.receive(13),
            (Bytes{0x12, 0x34, 0x00, 0x00, 0x00, 0x07, 0x01, 0x04, 0x04, 0x00, 0x31, 0x00, 0x12}));
}

TEST_F(ModbusTcp, IdleTimeoutClosesSilentAndHalfSentClients) {
  TcpOptions tcp = writers({});
  tcp.idle_timeout_us = 300'000;
  start(tcp);
  RawClient silent(server_->tcp_port());
  RawClient half(server_->tcp_port());
  half.send({0x00, 0x01, 0x00, 0x00, 0x00});
  EXPECT_TRUE(silent.closed_by_server());
  EXPECT_TRUE(half.closed_by_server());
  EXPECT_EQ(server_->counters().clients_idle_closed, 2u);
  EXPECT_EQ(pymodbus("read-input 0 1"), "49");
}

TEST_F(ModbusTcp, ClientsOverTheLimitAreTurnedAway) {
  TcpOptions tcp = writers({});
  tcp.max_clients = 2;
  start(tcp);
  RawClient first(server_->tcp_port()), second(server_->tcp_port());
  first.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x09, 0x00, 0x01});
  EXPECT_EQ(first.receive(11).size(), 11u);  // both accepted by now
  RawClient third(server_->tcp_port());
  EXPECT_TRUE(third.closed_by_server());
  EXPECT_EQ(server_->counters().clients_rejected, 1u);
}

TEST_F(ModbusTcp, HeartbeatLossRaisesTheFaultBitUntilTheNextBeat) {
  start(writers({"127.0.0.1"}), 1'000'000);
  EXPECT_FALSE(server_->heartbeat_lost());  // not monitored before the first beat
  ASSERT_EQ(pymodbus("write 0 1"), "ok");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!server_->heartbeat_lost() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(server_->heartbeat_lost());
  // Fault (3), tracking enabled, left valid; faults 0x12 plus heartbeat lost 0x08.
  EXPECT_EQ(pymodbus("read-input 0 2"), std::to_string(0x33) + " " + std::to_string(0x1A));
  // A beat and a read straight after it, well within the timeout: running, no heartbeat fault.
  RawClient raw(server_->tcp_port());
  raw.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x00, 0x00, 0x00, 0x02});
  EXPECT_EQ(raw.receive(12).size(), 12u);
  raw.send({0x00, 0x02, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x00, 0x00, 0x02});
  EXPECT_EQ(raw.receive(13),
            (Bytes{0x00, 0x02, 0x00, 0x00, 0x00, 0x07, 0x01, 0x04, 0x04, 0x00, 0x31, 0x00, 0x12}));
  EXPECT_EQ(sink_.wait_for(2).size(), 2u);
}

}  // namespace
}  // namespace handgrid::drivers::modbus
