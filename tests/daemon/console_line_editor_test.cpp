// The console's line editing as picocom or screen drive it, byte by byte.
#include "daemon/console/line_editor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <string>
#include <vector>

namespace {

using handgrid::daemon::LineEditor;

// Feeds bytes; returns every finished line.
std::vector<std::string> type(LineEditor& editor, const std::string& bytes) {
  std::vector<std::string> lines;
  for (const char c : bytes) {
    const auto r = editor.feed(static_cast<unsigned char>(c));
    if (r.line) lines.push_back(*r.line);
  }
  return lines;
}

TEST(LineEditor, EnterFinishesALineOnceForCrLfAndLf) {
  LineEditor editor;
  EXPECT_EQ(type(editor, "status\r\n"), std::vector<std::string>{"status"});
  EXPECT_EQ(type(editor, "hands\n"), std::vector<std::string>{"hands"});
  EXPECT_EQ(type(editor, "cams\r"), std::vector<std::string>{"cams"});
}

TEST(LineEditor, BackspaceAndDeleteEraseBeforeTheCursor) {
  LineEditor editor;
  EXPECT_EQ(type(editor, "statsu\x7f\x7fus\r"), std::vector<std::string>{"status"});
  EXPECT_EQ(type(editor, "x\b\bab\r"), std::vector<std::string>{"ab"});
}

TEST(LineEditor, ArrowsMoveTheCursorAndInsertInPlace) {
  LineEditor editor;
  // "sttus", left x3, insert 'a' after "st": "status".
  EXPECT_EQ(type(editor, "sttus\x1b[D\x1b[D\x1b[Da\r"), std::vector<std::string>{"status"});
  // Home, insert, End, append.
  EXPECT_EQ(type(editor, "onfig\x1b[Hc\x1b[F show\r"), std::vector<std::string>{"config show"});
  // Ctrl-A / Ctrl-E do the same.
  EXPECT_EQ(type(editor, "ersion\x01v\x05!\r"), std::vector<std::string>{"version!"});
  // The Delete key erases under the cursor.
  EXPECT_EQ(type(editor, "hanxds\x1b[D\x1b[D\x1b[D\x1b[3~\r"), std::vector<std::string>{"hands"});
}

TEST(LineEditor, UpAndDownWalkTheHistory) {
  LineEditor editor;
  type(editor, "status\rcams\r");
  EXPECT_EQ(type(editor, "\x1b[A\r"), std::vector<std::string>{"cams"});
  EXPECT_EQ(type(editor, "\x1b[A\x1b[A\x1b[A\r"), std::vector<std::string>{"status"});
  // Down past the newest entry gives an empty line to type on.
  EXPECT_EQ(type(editor, "\x1b[A\x1b[B\x1b[Bgrid\r"), std::vector<std::string>{"grid"});
  // Repeating a command does not fill the history with copies; recalling an older one adds it.
  type(editor, "grid\rgrid\r");
  EXPECT_EQ(editor.history(), (std::deque<std::string>{"status", "cams", "status", "grid"}));
}

TEST(LineEditor, HistoryKeepsOnlyTheNewestLines) {
  LineEditor editor;
  for (std::size_t i = 0; i < LineEditor::kHistory + 10; ++i) {
    type(editor, "cmd" + std::to_string(i) + "\r");
  }
  EXPECT_EQ(editor.history().size(), LineEditor::kHistory);
  EXPECT_EQ(editor.history().front(), "cmd10");
}

TEST(LineEditor, CtrlCAbandonsTheLineAndCtrlUClearsIt) {
  LineEditor editor;
  const auto r = [&] {
    type(editor, "config set");
    return editor.feed(0x03);
  }();
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.line);
  EXPECT_EQ(editor.buffer(), "");
  EXPECT_EQ(type(editor, "garbage\x15status\r"), std::vector<std::string>{"status"});
}

TEST(LineEditor, OverlongLinesStopAtTheLimitWithABell) {
  LineEditor editor;
  const std::string long_text(LineEditor::kMaxLine + 50, 'a');
  std::string bells;
  for (const char c : long_text) bells += editor.feed(static_cast<unsigned char>(c)).echo;
  EXPECT_EQ(editor.buffer().size(), LineEditor::kMaxLine);
  EXPECT_EQ(std::count(bells.begin(), bells.end(), '\a'), 50);
}

TEST(LineEditor, BinaryNoiseAndUnknownSequencesAreDropped) {
  LineEditor editor;
  std::string noise;
  for (int b = 0x80; b <= 0xff; ++b) noise += static_cast<char>(b);
  noise += "\x02\x04\x06\x07\x0b\x0c\x0e\x1f";
  noise += "\x1b[15~\x1b[1;5P\x1bOP\x1b[<0;12;5M";  // F5, Ctrl-F1, F1, a mouse report
  noise += "\x1b[" + std::string(40, '9') + "m";    // an overlong sequence
  EXPECT_EQ(type(editor, noise + "version\r"), std::vector<std::string>{"version"});
}

TEST(LineEditor, EchoRedrawsTheTailWhenInsertingInTheMiddle) {
  LineEditor editor;
  type(editor, "ac\x1b[D");
  const auto r = editor.feed('b');
  EXPECT_EQ(r.echo, "bc\x1b[1D");
  EXPECT_EQ(editor.buffer(), "abc");
  EXPECT_EQ(editor.cursor(), 2u);
}

}  // namespace
