// The console's command table, help and PIN lock.
#include "daemon/console/command_interpreter.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using handgrid::daemon::CommandInterpreter;
using handgrid::daemon::ConsoleCommand;
using handgrid::daemon::ConsoleReply;

CommandInterpreter with_commands(const std::string& pin, int& resets) {
  CommandInterpreter interpreter(pin);
  interpreter.add(
      {"version", "version", "print the version", false, [](const std::vector<std::string>&) {
         return ConsoleReply{"handgridd 1\n", {}};
       }});
  interpreter.add({"reset", "reset", "reset the step counters", true,
                   [&resets](const std::vector<std::string>&) {
                     ++resets;
                     return ConsoleReply{"steps reset\n", {}};
                   }});
  interpreter.add({"echo", "echo WORDS...", "print the words, one a line", false,
                   [](const std::vector<std::string>& args) {
                     ConsoleReply r;
                     for (std::size_t i = 1; i < args.size(); ++i) r.text += args[i] + "\n";
                     return r;
                   }});
  interpreter.add(
      {"fail", "fail", "throws", false, [](const std::vector<std::string>&) -> ConsoleReply {
         throw std::runtime_error("camera cam1 is not open");
       }});
  return interpreter;
}

TEST(CommandInterpreter, RunsCommandsAndSaysWhatIsUnknown) {
  int resets = 0;
  auto c = with_commands("", resets);
  EXPECT_EQ(c.execute("version").text, "handgridd 1\n");
  EXPECT_EQ(c.execute("  version  ").text, "handgridd 1\n");
  EXPECT_EQ(c.execute("").text, "");
  EXPECT_EQ(c.execute("verison").text, "unknown command 'verison' (type help)\n");
}

TEST(CommandInterpreter, HelpListsEveryCommandAndExplainsOne) {
  int resets = 0;
  auto c = with_commands("1234", resets);
  const std::string all = c.execute("help").text;
  for (const char* name : {"version", "reset", "echo", "unlock PIN"}) {
    EXPECT_NE(all.find(name), std::string::npos) << name;
  }
  EXPECT_NE(all.find("reset                       * reset the step counters"), std::string::npos)
      << all;
  EXPECT_EQ(c.execute("help reset").text,
            "usage: reset\n  reset the step counters\n  needs `unlock PIN` first\n");
  EXPECT_EQ(c.execute("help nothing").text,
            "help: no command 'nothing' (type help for the list)\n");
}

TEST(CommandInterpreter, StateChangingCommandsNeedThePin) {
  int resets = 0;
  auto c = with_commands("1234", resets);
  EXPECT_FALSE(c.unlocked());
  EXPECT_EQ(c.execute("reset").text, "reset: locked; `unlock PIN` first\n");
  EXPECT_EQ(resets, 0);
  EXPECT_NE(c.execute("unlock 0000").text.find("wrong PIN (1 failed attempts"), std::string::npos);
  EXPECT_FALSE(c.unlocked());
  EXPECT_EQ(c.execute("unlock 1234").text, "unlocked\n");
  EXPECT_EQ(c.execute("reset").text, "steps reset\n");
  EXPECT_EQ(resets, 1);
  EXPECT_EQ(c.execute("lock").text, "locked\n");
  EXPECT_EQ(c.execute("reset").text, "reset: locked; `unlock PIN` first\n");
  EXPECT_EQ(resets, 1);
}

TEST(CommandInterpreter, WithoutAPinTheConsoleIsOpen) {
  int resets = 0;
  auto c = with_commands("", resets);
  EXPECT_TRUE(c.unlocked());
  EXPECT_EQ(c.execute("reset").text, "steps reset\n");
}

TEST(CommandInterpreter, QuotesGroupWordsAndBadQuotingIsAnError) {
  int resets = 0;
  auto c = with_commands("", resets);
  EXPECT_EQ(c.execute("echo a \"b c\" \"d \\\"e\\\"\"").text, "a\nb c\nd \"e\"\n");
  EXPECT_EQ(c.execute("echo \"open").text, "error: unterminated quote\n");
  std::string many = "echo";
  for (int i = 0; i < 20; ++i) many += " w";
  EXPECT_EQ(c.execute(many).text, "error: too many words (at most 16)\n");
}

TEST(CommandInterpreter, ACommandThatThrowsReportsInsteadOfCrashing) {
  int resets = 0;
  auto c = with_commands("", resets);
  EXPECT_EQ(c.execute("fail").text, "fail: camera cam1 is not open\n");
}

TEST(CommandInterpreter, APinChangedByAReloadLocksTheConsoleAgain) {
  std::string pin;  // the configuration's console.pin, as a reload leaves it
  CommandInterpreter c(std::function<std::string()>([&pin] { return pin; }));
  int resets = 0;
  c.add({"reset", "reset", "reset the step counters", true,
         [&resets](const std::vector<std::string>&) {
           ++resets;
           return ConsoleReply{"steps reset\n", {}};
         }});
  EXPECT_EQ(c.execute("reset").text, "steps reset\n");
  pin = "4711";
  EXPECT_EQ(c.execute("reset").text, "reset: locked; `unlock PIN` first\n");
  EXPECT_NE(c.execute("unlock 1234").text.find("wrong PIN"), std::string::npos);
  EXPECT_EQ(c.execute("unlock 4711").text, "unlocked\n");
  EXPECT_EQ(c.execute("reset").text, "steps reset\n");
  pin = "";
  EXPECT_EQ(c.execute("lock").text, "no PIN is configured; the console stays unlocked\n");
  EXPECT_EQ(resets, 2);
}

}  // namespace
