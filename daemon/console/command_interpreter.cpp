#include "daemon/console/command_interpreter.hpp"

#include <exception>

namespace handgrid::daemon {

CommandInterpreter::CommandInterpreter(std::string pin)
    : pin_(std::move(pin)), unlocked_(pin_.empty()) {}

CommandInterpreter::CommandInterpreter(std::function<std::string()> pin_source)
    : pin_source_(std::move(pin_source)), pin_(pin_source_()), unlocked_(pin_.empty()) {}

void CommandInterpreter::follow_pin() {
  if (!pin_source_) return;
  std::string pin = pin_source_();
  if (pin == pin_) return;
  pin_ = std::move(pin);
  unlocked_ = pin_.empty();
}

void CommandInterpreter::add(ConsoleCommand command) {
  const std::string name = command.name;
  commands_[name] = std::move(command);
}

bool CommandInterpreter::split(std::string_view line, std::vector<std::string>& words,
                               std::string& error) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == line.size()) break;
    if (words.size() == kMaxArguments) {
      error = "too many words (at most " + std::to_string(kMaxArguments) + ")";
      return false;
    }
    std::string word;
    if (line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          word += line[i + 1];
          i += 2;
        } else if (line[i] == '"') {
          ++i;
          closed = true;
          break;
        } else {
          word += line[i++];
        }
      }
      if (!closed) {
        error = "unterminated quote";
        return false;
      }
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') word += line[i++];
    }
    words.push_back(std::move(word));
  }
  return true;
}

ConsoleReply CommandInterpreter::help(const std::vector<std::string>& args) const {
  ConsoleReply reply;
  if (args.size() > 1) {
    const auto found = commands_.find(args[1]);
    if (found == commands_.end()) {
      reply.text = "help: no command '" + args[1] + "' (type help for the list)\n";
      return reply;
    }
    reply.text = "usage: " + found->second.usage + "\n  " + found->second.help +
                 (found->second.changes_state ? "\n  needs `unlock PIN` first" : "") + "\n";
    return reply;
  }
  reply.text = "commands (help CMD for one; * needs `unlock PIN`):\n";
  for (const auto& [name, command] : commands_) {
    std::string usage = command.usage;
    if (usage.size() < 28) usage.resize(28, ' ');
    reply.text += "  " + usage + (command.changes_state ? "* " : "  ") + command.help + "\n";
  }
  reply.text +=
      "  help [CMD]                    this list\n"
      "  unlock PIN / lock             allow / forbid the commands marked *\n";
  return reply;
}

ConsoleReply CommandInterpreter::execute(std::string_view line) {
  std::vector<std::string> words;
  std::string error;
  ConsoleReply reply;
  if (!split(line, words, error)) {
    reply.text = "error: " + error + "\n";
    return reply;
  }
  if (words.empty()) return reply;
  follow_pin();
  const std::string& name = words[0];
  if (name == "help" || name == "?") return help(words);
  if (name == "lock") {
    unlocked_ = pin_.empty();
    reply.text = pin_.empty() ? "no PIN is configured; the console stays unlocked\n" : "locked\n";
    return reply;
  }
  if (name == "unlock") {
    if (pin_.empty() || (words.size() == 2 && words[1] == pin_)) {
      unlocked_ = true;
      failed_unlocks_ = 0;
      reply.text = "unlocked\n";
    } else {
      ++failed_unlocks_;
      reply.text = "unlock: wrong PIN (" + std::to_string(failed_unlocks_) +
                   " failed attempts; the PIN is console.pin in the configuration)\n";
    }
    return reply;
  }
  const auto found = commands_.find(name);
  if (found == commands_.end()) {
    reply.text = "unknown command '" + name + "' (type help)\n";
    return reply;
  }
  if (found->second.changes_state && !unlocked_) {
    reply.text = name + ": locked; `unlock PIN` first\n";
    return reply;
  }
  try {
    return found->second.run(words);
  } catch (const std::exception& e) {
    reply.text = name + ": " + e.what() + "\n";
    return reply;
  }
}

}  // namespace handgrid::daemon
