// The console served on a pty, driven from the master side as a terminal program would be.
#include "daemon/console/console_session.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace {

using handgrid::daemon::CommandInterpreter;
using handgrid::daemon::ConsoleReply;
using handgrid::daemon::ConsoleSession;

class PtyConsole : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(::openpty(&master_, &slave_, nullptr, nullptr, nullptr), 0);
    ASSERT_TRUE(handgrid::daemon::make_terminal_raw(slave_));
    interpreter_.add(
        {"version", "version", "print the version", false, [](const std::vector<std::string>&) {
           return ConsoleReply{"handgridd 0.1.0\n", {}};
         }});
    interpreter_.add({"hands", "hands", "live positions until a key", false,
                      [this](const std::vector<std::string>&) {
                        ConsoleReply r;
                        r.stream = [this] {
                          return "left 0.500 0.100 0.050 #" + std::to_string(++updates_) + "\n";
                        };
                        return r;
                      }});
    session_ = std::thread([this] {
      ConsoleSession session(slave_, interpreter_, "handgridd console\n", 20);
      hung_up_ = session.serve(stop_);
    });
  }
  void TearDown() override {
    stop_ = true;
    if (session_.joinable()) session_.join();
    if (master_ >= 0) ::close(master_);
    ::close(slave_);
  }

  void send(const std::string& bytes) {
    ASSERT_EQ(::write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  // Reads from the terminal until `text` has appeared; returns all read so far.
  std::string read_until(const std::string& text, int timeout_ms = 10000) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (seen_.find(text) == std::string::npos && std::chrono::steady_clock::now() < deadline) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 100) == 1) {
        char buffer[1024];
        const ssize_t n = ::read(master_, buffer, sizeof(buffer));
        if (n > 0) seen_.append(buffer, static_cast<std::size_t>(n));
      }
    }
    return seen_;
  }

  int master_ = -1;
  int slave_ = -1;
  CommandInterpreter interpreter_{""};
  std::atomic<bool> stop_{false};
  bool hung_up_ = false;
  int updates_ = 0;
  std::thread session_;
  std::string seen_;
};

TEST_F(PtyConsole, GreetsRunsACommandAndPromptsAgain) {
  EXPECT_NE(read_until("# ").find("handgridd console\r\n"), std::string::npos);
  send("version\r");
  const std::string out = read_until("handgridd 0.1.0\r\n\r\x1b[K# ");
  EXPECT_NE(out.find("version\r\nhandgridd 0.1.0\r\n\r\x1b[K# "), std::string::npos) << out;
}

TEST_F(PtyConsole, StreamsUntilAKeyIsPressed) {
  read_until("# ");
  send("hands\r");
  read_until("#3\r\n");
  send("q");
  const std::string out = read_until("\r\n# ");
  const int at_stop = updates_;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_LE(updates_, at_stop + 1) << "the stream went on after the key";
  send("version\r");
  EXPECT_NE(read_until("handgridd 0.1.0").find("handgridd 0.1.0"), std::string::npos);
}

TEST_F(PtyConsole, SurvivesGarbageAndKeepsServing) {
  read_until("# ");
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 131 + 7) % 256);
  send(garbage);
  send("\x15version\r");
  EXPECT_NE(read_until("handgridd 0.1.0").find("handgridd 0.1.0"), std::string::npos);
}

TEST_F(PtyConsole, AClosedTerminalEndsTheSessionAsAHangUp) {
  read_until("# ");
  ::close(master_);
  master_ = -1;
  session_.join();
  EXPECT_TRUE(hung_up_);
}

}  // namespace
