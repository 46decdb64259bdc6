// The MBAP header (7 bytes: transaction, protocol 0, length, unit) says how long the frame is;
// a header that breaks the protocol closes the connection, since the stream cannot be
// resynchronised after it. The unit identifier is not checked (echoed back by libmodbus).
#include "drivers/modbus/tcp_endpoint.hpp"

#include "drivers/modbus/request_handler.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace handgrid::drivers::modbus {
namespace {

constexpr std::size_t kMbapLength = 7;
constexpr int kPollCapMs = 1000;
constexpr int kFramesPerRound = 8;

struct Client {
  int fd = -1;
  bool may_write = false;
  std::array<std::uint8_t, MODBUS_TCP_MAX_ADU_LENGTH> frame{};
  std::size_t filled = 0;
  std::int64_t last_activity_us = 0;
};

// Bytes the frame being received needs in all; 0 when its header breaks the protocol.
std::size_t frame_length(const Client& client) {
  if (client.filled < kMbapLength) return kMbapLength;
  const unsigned protocol = (client.frame[2] << 8) | client.frame[3];
  const unsigned length = (client.frame[4] << 8) | client.frame[5];  // unit id + PDU
  if (protocol != 0 || length < 2 || length > MODBUS_MAX_PDU_LENGTH + 1) return 0;
  return 6 + length;
}

// Until the first client's idle deadline, so idle clients are closed on time.
int poll_timeout_ms(const std::vector<std::unique_ptr<Client>>& clients,
                    std::int64_t idle_timeout_us) {
  std::int64_t timeout_ms = kPollCapMs;
  const std::int64_t now_us = monotonic_now_us();
  for (const auto& client : clients) {
    const std::int64_t left_us = client->last_activity_us + idle_timeout_us - now_us;
    timeout_ms = std::min(timeout_ms, std::max<std::int64_t>(0, left_us / 1000 + 1));
  }
  return static_cast<int>(timeout_ms);
}

std::string endpoint_name(const TcpOptions& options) {
  return options.address + ":" + std::to_string(options.port);
}

}  // namespace

TcpEndpoint::TcpEndpoint(const TcpOptions& options, ServedState& served)
    : options_(options), allowlist_(options.write_allowlist), served_(served) {}

TcpEndpoint::~TcpEndpoint() {
  stop();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

void TcpEndpoint::start() {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(options_.port);
  if (inet_pton(AF_INET, options_.address.c_str(), &address.sin_addr) != 1) {
    throw ModbusError("Modbus TCP: '" + options_.address +
                      "' is not an IPv4 address (set outputs.modbus.tcp.address, e.g. 0.0.0.0)");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (listen_fd_ < 0 || wake_fd_ < 0) {
    throw ModbusError(std::string("Modbus TCP: cannot create a socket: ") + std::strerror(errno));
  }
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, options_.max_clients) != 0) {
    const int error = errno;
    throw ModbusError("Modbus TCP: cannot listen on " + endpoint_name(options_) + ": " +
                      std::strerror(error) +
                      (error == EACCES       ? " (ports below 1024 need CAP_NET_BIND_SERVICE)"
                       : error == EADDRINUSE ? " (another program uses the port: stop it or set "
                                               "outputs.modbus.tcp.port)"
                                             : ""));
  }
  socklen_t length = sizeof address;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  bound_port_ = ntohs(address.sin_port);
  stopping_ = false;
  thread_ = std::thread([this] { serve(); });
}

void TcpEndpoint::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto written = ::write(wake_fd_, &one, sizeof one);
  thread_.join();
}

void TcpEndpoint::serve() {
  // Only used to build and send replies; its socket is set to the client being answered.
  std::unique_ptr<modbus_t, decltype(&modbus_free)> ctx(modbus_new_tcp("127.0.0.1", 502),
                                                        &modbus_free);
  RequestHandler handler(served_, 0);
  std::vector<std::unique_ptr<Client>> clients;
  std::vector<pollfd> fds;
  auto close_client = [&](std::size_t i) {
    ::close(clients[i]->fd);
    clients.erase(clients.begin() + static_cast<std::ptrdiff_t>(i));
  };

  while (!stopping_) {
    fds.assign({{wake_fd_, POLLIN, 0}, {listen_fd_, POLLIN, 0}});
    for (const auto& client : clients) fds.push_back({client->fd, POLLIN, 0});
    ::poll(fds.data(), fds.size(), poll_timeout_ms(clients, options_.idle_timeout_us));
    if (stopping_) break;
    const std::int64_t now_us = monotonic_now_us();

    // Clients first, indexed as polled; accepting afterwards keeps the indices valid.
    for (std::size_t i = clients.size(); i-- > 0;) {
      Client& client = *clients[i];
      const short events = fds[i + 2].revents;
      bool keep = true;
      if (events & (POLLIN | POLLHUP | POLLERR)) {
        // A client streaming requests is answered a few at a time, between the others' turns.
        int frames_this_round = 0;
        while (keep && frames_this_round < kFramesPerRound) {
          std::size_t wanted = frame_length(client);
          if (wanted == 0) {
            served_.counters.malformed_frames++;
            keep = false;
            break;
          }
          const ssize_t got =
              ::recv(client.fd, client.frame.data() + client.filled, wanted - client.filled, 0);
          if (got == 0 || (got < 0 && errno != EAGAIN && errno != EINTR)) {
            keep = false;
          } else if (got < 0) {
            break;
          } else {
            client.filled += static_cast<std::size_t>(got);
            client.last_activity_us = now_us;
            wanted = frame_length(client);
            if (wanted != 0 && client.filled == wanted && wanted > kMbapLength) {
              modbus_set_socket(ctx.get(), client.fd);
              keep = handler.handle(ctx.get(), client.frame.data(), static_cast<int>(wanted),
                                    client.may_write, false);
              client.filled = 0;
              ++frames_this_round;
            }
          }
        }
      }
      if (keep && now_us - client.last_activity_us > options_.idle_timeout_us) {
        served_.counters.clients_idle_closed++;
        keep = false;
      }
      if (!keep) close_client(i);
    }

    if (fds[1].revents & POLLIN) {
      for (;;) {
        sockaddr_in peer{};
        socklen_t length = sizeof peer;
        const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &length,
                                 SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) break;
        if (static_cast<int>(clients.size()) >= options_.max_clients) {
          served_.counters.clients_rejected++;
          ::close(fd);
          continue;
        }
        const int yes = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
        auto client = std::make_unique<Client>();
        client->fd = fd;
        client->may_write = allowlist_.allows(ntohl(peer.sin_addr.s_addr));
        client->last_activity_us = now_us;
        clients.push_back(std::move(client));
        served_.counters.clients_accepted++;
      }
    }
  }
  for (const auto& client : clients) ::close(client->fd);
}

}  // namespace handgrid::drivers::modbus
