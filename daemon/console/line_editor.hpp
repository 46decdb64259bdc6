// The serial console's line discipline, done by the daemon itself because a UART or pty in raw
// mode delivers every byte: printable text, editing keys and escape sequences from picocom or
// screen, and whatever noise a loose cable makes. Pure: bytes in, echo bytes and finished lines
// out. Never grows without bound: lines longer than kMaxLine are refused with a bell, history
// keeps the last kHistory lines.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

namespace handgrid::daemon {

class LineEditor {
 public:
  static constexpr std::size_t kMaxLine = 200;
  static constexpr std::size_t kHistory = 32;

  struct Result {
    std::string echo;                 // bytes to send back to the terminal
    std::optional<std::string> line;  // a line the user finished with Enter
    bool interrupted = false;         // Ctrl-C: abandon the line (and any streaming command)
  };

  // Feeds one byte. At most one line is finished per byte.
  Result feed(unsigned char byte);

  // What a redraw shows: the prompt and the line being edited, cursor in place.
  std::string redraw(std::string_view prompt) const;
  const std::string& buffer() const { return buffer_; }
  std::size_t cursor() const { return cursor_; }
  const std::deque<std::string>& history() const { return history_; }

 private:
  enum class Escape { none, esc, csi };
  void insert(unsigned char byte, Result& r);
  void erase_before_cursor(Result& r);
  void replace_line(const std::string& text, Result& r);
  void handle_csi(unsigned char final_byte, Result& r);

  std::string buffer_;
  std::size_t cursor_ = 0;
  std::deque<std::string> history_;
  std::size_t history_index_ = 0;  // == history_.size() when editing a new line
  Escape escape_ = Escape::none;
  std::string csi_params_;
  bool last_was_cr_ = false;
};

}  // namespace handgrid::daemon
