#include "daemon/console/console_session.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace handgrid::daemon {

namespace {

speed_t baud_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      return 0;
  }
}

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

bool make_terminal_raw(int fd) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return false;
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  return ::tcsetattr(fd, TCSANOW, &t) == 0;
}

int open_serial_console(const std::string& device, int baud) {
  const speed_t speed = baud_constant(baud);
  if (speed == 0) {
    throw std::runtime_error("console: baud " + std::to_string(baud) +
                             " is not a standard rate (use 9600 ... 921600, usually 115200)");
  }
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error("console: cannot open " + device + ": " + std::strerror(errno) +
                             " (check console.device in the configuration, that the UART is "
                             "enabled on the board and that handgridd is in the dialout group)");
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    ::close(fd);
    throw std::runtime_error("console: " + device + " is not a serial port");
  }
  ::cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    ::close(fd);
    throw std::runtime_error("console: cannot configure " + device + ": " + std::strerror(errno));
  }
  return fd;
}

ConsoleSession::ConsoleSession(int fd, CommandInterpreter& interpreter, std::string banner,
                               int stream_period_ms)
    : fd_(fd),
      interpreter_(interpreter),
      banner_(std::move(banner)),
      stream_period_ms_(stream_period_ms) {
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

void ConsoleSession::write_raw(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      bytes_dropped_ += bytes.size() - done;  // full or gone: drop, never wait
      return;
    }
  }
}

void ConsoleSession::write_text(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (const char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  write_raw(out);
}

void ConsoleSession::prompt() { write_raw(editor_.redraw(interpreter_.unlocked() ? "# " : "> ")); }

bool ConsoleSession::serve(const std::atomic<bool>& stop) {
  write_text(banner_);
  prompt();
  std::function<std::string()> stream;
  std::int64_t next_stream_ms = 0;
  unsigned char buffer[256];
  while (!stop.load()) {
    pollfd p{fd_, POLLIN, 0};
    const int timeout_ms = stream ? stream_period_ms_ : 100;
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0 && errno != EINTR) return true;
    if (ready > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 &&
        (p.revents & POLLIN) == 0) {
      return true;
    }
    if (ready > 0 && (p.revents & POLLIN) != 0) {
      const ssize_t n = ::read(fd_, buffer, sizeof(buffer));
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) return true;
      for (ssize_t i = 0; i < n; ++i) {
        if (stream) {  // any key ends a streaming command
          stream = nullptr;
          write_text("\n");
          prompt();
          continue;
        }
        const LineEditor::Result r = editor_.feed(buffer[i]);
        write_raw(r.echo);
        if (r.interrupted) prompt();
        if (!r.line) continue;
        const ConsoleReply reply = interpreter_.execute(*r.line);
        write_text(reply.text);
        if (reply.stream) {
          stream = reply.stream;
          next_stream_ms = 0;
        } else {
          prompt();
        }
      }
    }
    if (stream && now_ms() >= next_stream_ms) {
      write_text(stream());
      next_stream_ms = now_ms() + stream_period_ms_;
    }
  }
  return false;
}

}  // namespace handgrid::daemon
