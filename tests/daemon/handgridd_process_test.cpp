// handgridd itself, as systemd and a field engineer meet it: started on a replay with its
// console on a pty the test drives as a terminal would, READY/STATUS/WATCHDOG on a notify socket
// the test owns, a broken and a good configuration file, SIGHUP reloads, and a replay told to
// hold (cameras.replay.hold_after_frames) so the frame loop stalls and the watchdog must stop.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const fs::path kDaemon = fs::path(HANDGRID_BIN_DIR) / "handgridd";

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The AF_UNIX datagram socket systemd would listen on, read at once by a thread of its own as
// systemd reads it (a receiver that stops reading fills the queue and loses messages).
class NotifySocket {
 public:
  explicit NotifySocket(fs::path path) : path_(std::move(path)) {
    fs::remove(path_);
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0) << path_;
    reader_ = std::thread([this] {
      while (!stop_) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, 50) != 1) continue;
        char buffer[1024];
        const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
        if (n <= 0) continue;
        std::lock_guard lock(mutex_);
        messages_.push_back({Clock::now(), std::string(buffer, static_cast<std::size_t>(n))});
      }
    });
  }
  ~NotifySocket() {
    stop_ = true;
    reader_.join();
    ::close(fd_);
    fs::remove(path_);
  }
  const fs::path& path() const { return path_; }

  struct Message {
    Clock::time_point received;
    std::string text;
  };
  std::vector<Message> messages() {
    std::lock_guard lock(mutex_);
    return messages_;
  }
  // Waits until a message containing `text` has arrived; false at the deadline.
  bool wait_for(const std::string& text, int timeout_ms) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (Clock::now() < deadline) {
      for (const auto& m : messages()) {
        if (m.text.find(text) != std::string::npos) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  std::string all() {
    std::string text;
    for (const auto& m : messages()) text += m.text + "\n";
    return text;
  }

 private:
  fs::path path_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<Message> messages_;
  std::thread reader_;
};

class Handgridd : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("handgridd_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_file_ = dir_ / "handgrid.yaml";
    log_file_ = dir_ / "handgridd.log";
    ASSERT_EQ(::openpty(&master_, &slave_, nullptr, nullptr, nullptr), 0);
    pts_ = ::ptsname(master_);
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(master_);
    ::close(slave_);
  }

  // A replay of the short recording at its recorded pace, looping, console on the pty.
  // `replay_extra` goes into cameras.replay, `log_extra` into log.
  std::string config_text(const std::string& replay_extra,
                          const std::string& log_extra = "") const {
    return "cameras:\n  replay:\n    recording: " + std::string(HANDGRID_PROGRAMS_RECORDING) +
           "\n    loop: true\n" + replay_extra +
           "recognition:\n  enabled: false\n"
           "log:\n  hand_positions_hz: 0\n" +
           log_extra + "console:\n  device: " + pts_ + "\n  pin: \"2468\"\n";
  }
  void write_config(const std::string& text) {
    const fs::path temp = config_file_.string() + ".tmp";
    std::ofstream(temp) << text;
    fs::rename(temp, config_file_);
  }

  void start(NotifySocket* notify, long watchdog_usec = 0) {
    pid_ = ::fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      const int log = ::open(log_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
      if (notify != nullptr) ::setenv("NOTIFY_SOCKET", notify->path().c_str(), 1);
      if (watchdog_usec > 0) ::setenv("WATCHDOG_USEC", std::to_string(watchdog_usec).c_str(), 1);
      ::execl(kDaemon.c_str(), "handgridd", "--config", config_file_.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  // Exit code once the daemon ended within the timeout; -1 when it did not.
  int wait_exit(int timeout_ms) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (Clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  bool alive() const { return pid_ > 0 && ::waitpid(pid_, nullptr, WNOHANG) == 0; }

  // The terminal side: type a line, read what the console answers up to its next prompt.
  std::string command(const std::string& line, int timeout_ms = 10000) {
    seen_.clear();
    const std::string typed = line + "\r";
    EXPECT_EQ(::write(master_, typed.data(), typed.size()), static_cast<ssize_t>(typed.size()));
    return read_until_prompt(timeout_ms);
  }
  // The console's prompt after an answer: `# ` unlocked, `> ` locked.
  std::string read_until_prompt(int timeout_ms) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    const auto prompted = [this] {
      return seen_.size() >= 6 && seen_.compare(seen_.size() - 6, 4, "\r\x1b[K") == 0 &&
             (seen_.compare(seen_.size() - 2, 2, "# ") == 0 ||
              seen_.compare(seen_.size() - 2, 2, "> ") == 0) &&
             seen_.find("\r\n") != std::string::npos;
    };
    while (!prompted() && Clock::now() < deadline) read_until("\x1b[K", 100);
    return seen_;
  }
  // Reads for at most timeout_ms, returning early once `text` has arrived in this read.
  std::string read_until(const std::string& text, int timeout_ms) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    const std::size_t from = seen_.size();
    while (seen_.find(text, from) == std::string::npos && Clock::now() < deadline) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 100) == 1) {
        char buffer[4096];
        const ssize_t n = ::read(master_, buffer, sizeof(buffer));
        if (n > 0) seen_.append(buffer, static_cast<std::size_t>(n));
      }
    }
    return seen_;
  }
  // Repeats `status` until its answer contains `text`.
  std::string status_until(const std::string& text, int timeout_ms = 20000) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    std::string answer;
    while (Clock::now() < deadline) {
      answer = command("status");
      if (answer.find(text) != std::string::npos) return answer;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return answer;
  }
  static std::string faults_in(const std::string& status) {
    std::smatch m;
    return std::regex_search(status, m, std::regex("faults: ([a-z_, ]+)\r\n")) ? m[1].str() : "";
  }
  static long pairs_in(const std::string& status) {
    std::smatch m;
    return std::regex_search(status, m, std::regex("pairs ([0-9]+),")) ? std::stol(m[1]) : -1;
  }

  fs::path dir_, config_file_, log_file_;
  int master_ = -1, slave_ = -1;
  std::string pts_;
  pid_t pid_ = -1;
  std::string seen_;
};

TEST_F(Handgridd, ABrokenConfigurationIsRefusedAtStartWithEveryProblem) {
  write_config(config_text("") + "grid:\n  step_m: fast\ntracker:\n  scale_level: 9\n");
  start(nullptr);
  EXPECT_EQ(wait_exit(30000), 1);
  const std::string log = read_file(log_file_);
  EXPECT_NE(log.find(config_file_.string() + ":13:11: grid.step_m: 'fast' is not a number"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("tracker.scale_level: 9 is out of range"), std::string::npos) << log;
  EXPECT_NE(log.find("configuration rejected; nothing was started"), std::string::npos) << log;
}

TEST_F(Handgridd, ReloadsOnSighupAndKeepsTrackingThroughABrokenFile) {
  const std::string good = config_text("");
  write_config(good);
  NotifySocket notify(dir_ / "notify.sock");
  start(&notify);
  ASSERT_TRUE(notify.wait_for("READY=1", 60000)) << read_file(log_file_);
  read_until_prompt(10000);
  std::string status = status_until("state: running");
  ASSERT_NE(status.find("state: running"), std::string::npos) << status;
  EXPECT_NE(status.find("config: running on the configuration it started with"), std::string::npos)
      << status;

  // A broken file: refused, said why, the status bit up, tracking goes on.
  write_config(good + "grid:\n  step_m: fast\n");
  ASSERT_EQ(::kill(pid_, SIGHUP), 0);
  status = status_until("rejected");
  EXPECT_NE(status.find("config: reload of " + config_file_.string() +
                        " rejected, still running on the previous configuration: " +
                        config_file_.string() + ":13:11: grid.step_m: 'fast' is not a number"),
            std::string::npos)
      << status;
  // The outputs take the bit on their next tick.
  status = status_until("state: degraded");
  EXPECT_NE(status.find("state: degraded (last configuration reload rejected"), std::string::npos)
      << status;
  EXPECT_TRUE(faults_in(status).ends_with("config")) << status;
  const long pairs_then = pairs_in(status);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const long pairs_now = pairs_in(command("status"));
  EXPECT_GT(pairs_now, pairs_then) << "tracking stopped after the rejected reload";
  EXPECT_NE(read_file(log_file_).find("rejected, still running on the previous configuration"),
            std::string::npos);

  // A good file again: accepted, the live key applied, the other waiting for a restart.
  write_config(config_text("", "  level: debug\n") + "tracker:\n  scale_level: 2\n");
  ASSERT_EQ(::kill(pid_, SIGHUP), 0);
  status = status_until("accepted");
  EXPECT_NE(status.find("config: reload of " + config_file_.string() +
                        " accepted; applied now: log.level; needs a restart to take effect: "
                        "tracker.scale_level"),
            std::string::npos)
      << status;
  status = status_until("state: running");
  // The config bit is down again (camera_degraded may come and go on a loaded machine).
  EXPECT_EQ(faults_in(status).find("config"), std::string::npos) << status;
  EXPECT_NE(command("config get log.level").find("log.level: debug\r\n"), std::string::npos);
  EXPECT_NE(command("config get tracker.scale_level")
                .find("tracker.scale_level: 2\r\n  running with 1 until a restart"),
            std::string::npos)
      << seen_;

  ASSERT_EQ(::kill(pid_, SIGTERM), 0);
  EXPECT_EQ(wait_exit(10000), 0);
  EXPECT_TRUE(notify.wait_for("STOPPING=1", 5000)) << notify.all();
}

TEST_F(Handgridd, ConsoleChangesAndSavesTheConfigurationOnlyWhenUnlocked) {
  const std::string original = config_text("");
  write_config(original);
  start(nullptr);
  read_until_prompt(60000);
  ASSERT_NE(status_until("state: running").find("state: running"), std::string::npos)
      << read_file(log_file_);

  EXPECT_NE(command("config set log.level warning").find("config set: locked; `unlock PIN` first"),
            std::string::npos)
      << seen_;
  EXPECT_NE(command("reset").find("reset: locked"), std::string::npos) << seen_;
  EXPECT_NE(command("unlock 1357").find("wrong PIN"), std::string::npos) << seen_;
  EXPECT_NE(command("unlock 2468").find("unlocked"), std::string::npos) << seen_;

  EXPECT_NE(command("config set grid.step_m 7").find("config set: refused, nothing changed"),
            std::string::npos)
      << seen_;
  EXPECT_NE(command("config set log.level warning")
                .find("config set accepted; applied now: log.level (not saved"),
            std::string::npos)
      << seen_;
  EXPECT_NE(command("log level").find("log level warning"), std::string::npos) << seen_;
  EXPECT_EQ(read_file(config_file_), original);
  EXPECT_NE(command("config save").find("saved to " + config_file_.string()), std::string::npos)
      << seen_;
  EXPECT_EQ(read_file(config_file_.string() + ".bak"), original);
  EXPECT_NE(read_file(config_file_).find("level: warning"), std::string::npos);
  EXPECT_NE(command("config check").find(config_file_.string() + " is valid"), std::string::npos)
      << seen_;
  EXPECT_NE(command("log level debug").find("log level debug"), std::string::npos) << seen_;
  // At info and above again, so the reset's log line shows.
  EXPECT_NE(command("reset").find("step counters reset"), std::string::npos) << seen_;
  const auto logged_until = Clock::now() + std::chrono::seconds(10);
  while (read_file(log_file_).find("the console reset the step counters") == std::string::npos &&
         Clock::now() < logged_until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_NE(read_file(log_file_).find("the console reset the step counters (left 0, right 0"),
            std::string::npos)
      << read_file(log_file_);
  // The default grid's 22 x 10 columns (1.1 x 0.5 m in 5 cm cells), one character each.
  const std::string grid = command("grid");
  EXPECT_NE(grid.find("far side up\r\n+----------------------+\r\n|"), std::string::npos) << grid;
  EXPECT_NE(grid.find("|\r\n+----------------------+\r\n worker's side"), std::string::npos)
      << grid;

  ASSERT_EQ(::kill(pid_, SIGTERM), 0);
  EXPECT_EQ(wait_exit(10000), 0);
}

TEST_F(Handgridd, AStalledFrameLoopStopsTheWatchdog) {
  // 90 frames per camera (1.5 s), then the replay holds like a hung driver.
  write_config(config_text("    hold_after_frames: 90\n") +
               "health:\n  stall_timeout_ms: 300\n  boot_grace_s: 60\n");
  NotifySocket notify(dir_ / "notify.sock");
  start(&notify, 200'000);
  ASSERT_TRUE(notify.wait_for("READY=1", 60000)) << read_file(log_file_);
  // Both cameras silent: both lost (cameras.lost_after_ms), and the loop stalls.
  ASSERT_TRUE(
      notify.wait_for("STATUS=fault (no camera delivers frames; no frame pair tracked for", 60000))
      << notify.all();
  // Stalled: for two seconds (ten watchdog periods) no WATCHDOG=1, with the process still
  // there, so systemd's WatchdogSec= would fire and restart it.
  const auto stalled_at = Clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  int fed_while_tracking = 0, fed_after_stall = 0;
  for (const auto& m : notify.messages()) {
    if (m.text != "WATCHDOG=1") continue;
    ++(m.received < stalled_at ? fed_while_tracking : fed_after_stall);
  }
  // Fed while frames flowed: 1.5 s of frames at one message per 100 ms half-period.
  EXPECT_GE(fed_while_tracking, 3) << notify.all();
  EXPECT_EQ(fed_after_stall, 0) << notify.all();
  EXPECT_TRUE(alive());
  EXPECT_NE(read_file(log_file_).find("holding after 90 frames (cameras.replay.hold_after_frames)"),
            std::string::npos);
  ASSERT_EQ(::kill(pid_, SIGTERM), 0);
  EXPECT_EQ(wait_exit(10000), 0);
}

}  // namespace
