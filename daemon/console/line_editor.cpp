#include "daemon/console/line_editor.hpp"

namespace handgrid::daemon {

namespace {

constexpr unsigned char kCtrlA = 0x01, kCtrlC = 0x03, kCtrlE = 0x05, kBackspace = 0x08,
                        kCtrlU = 0x15, kEscape = 0x1b, kDelete = 0x7f;

// Moves the terminal's cursor n columns left or right (VT100, which picocom and screen speak).
std::string cursor_left(std::size_t n) { return n == 0 ? "" : "\x1b[" + std::to_string(n) + "D"; }
std::string cursor_right(std::size_t n) { return n == 0 ? "" : "\x1b[" + std::to_string(n) + "C"; }

}  // namespace

LineEditor::Result LineEditor::feed(unsigned char byte) {
  Result r;
  const bool was_cr = last_was_cr_;
  last_was_cr_ = false;

  if (escape_ == Escape::esc) {
    escape_ = byte == '[' || byte == 'O' ? Escape::csi : Escape::none;
    csi_params_.clear();
    return r;
  }
  if (escape_ == Escape::csi) {
    if (byte >= 0x40 && byte <= 0x7e) {
      escape_ = Escape::none;
      handle_csi(byte, r);
    } else if (csi_params_.size() < 16) {
      csi_params_ += static_cast<char>(byte);
    }
    // Parameters beyond 16 bytes are noise: swallowed, without growing, until a final byte.
    return r;
  }

  switch (byte) {
    case '\r':
    case '\n': {
      // CR LF and LF CR from different terminals end one line, not two.
      if (byte == '\n' && was_cr) return r;
      last_was_cr_ = byte == '\r';
      r.echo = "\r\n";
      r.line = buffer_;
      if (!buffer_.empty() && (history_.empty() || history_.back() != buffer_)) {
        history_.push_back(buffer_);
        if (history_.size() > kHistory) history_.pop_front();
      }
      buffer_.clear();
      cursor_ = 0;
      history_index_ = history_.size();
      return r;
    }
    case kCtrlC:
      r.echo = "^C\r\n";
      r.interrupted = true;
      buffer_.clear();
      cursor_ = 0;
      history_index_ = history_.size();
      return r;
    case kBackspace:
    case kDelete:
      erase_before_cursor(r);
      return r;
    case kCtrlA:
      r.echo = cursor_left(cursor_);
      cursor_ = 0;
      return r;
    case kCtrlE:
      r.echo = cursor_right(buffer_.size() - cursor_);
      cursor_ = buffer_.size();
      return r;
    case kCtrlU:
      replace_line("", r);
      return r;
    case kEscape:
      escape_ = Escape::esc;
      return r;
    default:
      break;
  }
  if (byte >= 0x20 && byte < 0x7f) insert(byte, r);
  // Everything else (other control bytes, 8-bit noise) is dropped without an echo.
  return r;
}

void LineEditor::insert(unsigned char byte, Result& r) {
  if (buffer_.size() >= kMaxLine) {
    r.echo = "\a";
    return;
  }
  buffer_.insert(cursor_, 1, static_cast<char>(byte));
  const std::string tail = buffer_.substr(cursor_ + 1);
  ++cursor_;
  r.echo = std::string(1, static_cast<char>(byte)) + tail + cursor_left(tail.size());
}

void LineEditor::erase_before_cursor(Result& r) {
  if (cursor_ == 0) return;
  buffer_.erase(cursor_ - 1, 1);
  --cursor_;
  const std::string tail = buffer_.substr(cursor_);
  r.echo = "\b" + tail + " " + cursor_left(tail.size() + 1);
}

void LineEditor::replace_line(const std::string& text, Result& r) {
  r.echo = cursor_left(cursor_) + "\x1b[K" + text;
  buffer_ = text;
  cursor_ = buffer_.size();
}

void LineEditor::handle_csi(unsigned char final_byte, Result& r) {
  switch (final_byte) {
    case 'A':  // up: older history
      if (history_index_ > 0) {
        --history_index_;
        replace_line(history_[history_index_], r);
      }
      break;
    case 'B':  // down: newer history, then an empty line
      if (history_index_ < history_.size()) {
        ++history_index_;
        replace_line(history_index_ < history_.size() ? history_[history_index_] : "", r);
      }
      break;
    case 'C':
      if (cursor_ < buffer_.size()) {
        ++cursor_;
        r.echo = cursor_right(1);
      }
      break;
    case 'D':
      if (cursor_ > 0) {
        --cursor_;
        r.echo = cursor_left(1);
      }
      break;
    case 'H':
      r.echo = cursor_left(cursor_);
      cursor_ = 0;
      break;
    case 'F':
      r.echo = cursor_right(buffer_.size() - cursor_);
      cursor_ = buffer_.size();
      break;
    case '~':
      if (csi_params_ == "3" && cursor_ < buffer_.size()) {  // Delete key: erase under cursor
        buffer_.erase(cursor_, 1);
        const std::string tail = buffer_.substr(cursor_);
        r.echo = tail + " " + cursor_left(tail.size() + 1);
      }
      break;
    default:
      break;  // other keys (function keys, mouse reports) do nothing
  }
}

std::string LineEditor::redraw(std::string_view prompt) const {
  return "\r\x1b[K" + std::string(prompt) + buffer_ + cursor_left(buffer_.size() - cursor_);
}

}  // namespace handgrid::daemon
