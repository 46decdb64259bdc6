// One console on one terminal: a UART (/dev/ttyAMA0, /dev/ttyS0, a USB gadget port), a pty, or
// stdin. Reads bytes with poll, edits lines, runs commands, streams `hands`-style output until a
// key is pressed. Writes never block: a terminal that stops reading (flow control, an unplugged
// cable) loses console output, never the daemon's time.
#pragma once

#include "daemon/console/command_interpreter.hpp"
#include "daemon/console/line_editor.hpp"

#include <atomic>
#include <cstdint>
#include <string>

namespace handgrid::daemon {

// Opens a serial device raw, 8 data bits, no parity, 1 stop bit, no flow control, at `baud`
// (one of the standard rates). Throws std::runtime_error naming the device and what to check.
int open_serial_console(const std::string& device, int baud);
// Puts an already open terminal (a pty, stdin) into raw mode; false when fd is no terminal.
bool make_terminal_raw(int fd);

class ConsoleSession {
 public:
  // The session writes to and reads from `fd` but does not own it.
  ConsoleSession(int fd, CommandInterpreter& interpreter, std::string banner,
                 int stream_period_ms = 100);

  // Serves until `stop` is set (checked at least every 100 ms) or the terminal hangs up.
  // Returns true on a hang-up (cable or pty closed), false on stop.
  bool serve(const std::atomic<bool>& stop);

  std::uint64_t bytes_dropped() const { return bytes_dropped_; }

 private:
  void write_text(const std::string& text);  // \n becomes \r\n
  void write_raw(const std::string& bytes);
  void prompt();

  int fd_;
  CommandInterpreter& interpreter_;
  std::string banner_;
  int stream_period_ms_;
  LineEditor editor_;
  std::uint64_t bytes_dropped_ = 0;
};

}  // namespace handgrid::daemon
