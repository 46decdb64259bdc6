// The console's commands: a table of named commands with their usage and one-line help,
// `help`, and the PIN lock that guards every command that changes something (config set/save,
// record, reset). Pure: a line in, the text to print out; the session does the I/O.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace handgrid::daemon {

struct ConsoleReply {
  std::string text;
  // A streaming command (e.g. `hands`) returns a source of further lines; the session calls it
  // at its own rate until a key is pressed, and prints what it returns ("" prints nothing).
  std::function<std::string()> stream;
};

struct ConsoleCommand {
  std::string name;
  std::string usage;           // e.g. "config get KEY"
  std::string help;            // one line
  bool changes_state = false;  // needs `unlock PIN` first
  std::function<ConsoleReply(const std::vector<std::string>& args)> run;
};

class CommandInterpreter {
 public:
  static constexpr std::size_t kMaxArguments = 16;

  // An empty PIN leaves the console unlocked (the development config); the board configs set one.
  explicit CommandInterpreter(std::string pin);
  // The PIN as the configuration says now (a reload may change it); a changed PIN locks the
  // console again.
  explicit CommandInterpreter(std::function<std::string()> pin_source);

  // Adds a command; a second command of the same name replaces the first.
  void add(ConsoleCommand command);
  ConsoleReply execute(std::string_view line);
  bool unlocked() const { return unlocked_; }

  // Splits a line into words: blanks separate, double quotes group, backslash escapes inside
  // quotes. Returns false (with `error`) for an unterminated quote or too many words.
  static bool split(std::string_view line, std::vector<std::string>& words, std::string& error);

 private:
  ConsoleReply help(const std::vector<std::string>& args) const;
  void follow_pin();

  std::function<std::string()> pin_source_;
  std::string pin_;
  bool unlocked_;
  unsigned failed_unlocks_ = 0;
  std::map<std::string, ConsoleCommand> commands_;
};

}  // namespace handgrid::daemon
