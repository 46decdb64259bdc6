// Option parsing with messages that say which argument is wrong and what was expected.
#include "base/command_line.hpp"

#include <charconv>
#include <iostream>
#include <sstream>

namespace handgrid {

CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

CommandLine& CommandLine::option(const std::string& name, const std::string& metavar,
                                 const std::string& help, std::optional<std::string> default_value,
                                 bool required) {
  specs_.push_back({name, metavar, help, std::move(default_value), required, false, false});
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, "", help, std::nullopt, false, true, false});
  return *this;
}

CommandLine& CommandLine::positional(const std::string& name, const std::string& help,
                                     bool required) {
  specs_.push_back({name, name, help, std::nullopt, required, false, true});
  return *this;
}

const CommandLine::Spec& CommandLine::spec(const std::string& name) const {
  for (const Spec& s : specs_) {
    if (s.name == name) return s;
  }
  throw std::logic_error(program_ + ": option '" + name + "' was never declared");
}

bool CommandLine::parse(const std::vector<std::string>& args) {
  std::size_t next_positional = 0;
  std::vector<const Spec*> positionals;
  for (const Spec& s : specs_) {
    if (s.is_positional) positionals.push_back(&s);
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << help();
      return false;
    }
    if (arg.rfind("--", 0) == 0) {
      std::string name = arg.substr(2);
      std::optional<std::string> inline_value;
      if (const auto eq = name.find('='); eq != std::string::npos) {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      const Spec* found = nullptr;
      for (const Spec& s : specs_) {
        if (!s.is_positional && s.name == name) found = &s;
      }
      if (found == nullptr) {
        throw UsageError(program_ + ": unknown option '--" + name + "' (see " + program_ +
                         " --help)");
      }
      if (found->is_flag) {
        if (inline_value) throw UsageError(program_ + ": --" + name + " takes no value");
        values_.insert_or_assign(name, std::string(1, '1'));
      } else if (inline_value) {
        values_[name] = *inline_value;
      } else {
        if (i + 1 >= args.size()) {
          throw UsageError(program_ + ": --" + name + " needs a value (" + found->metavar + ")");
        }
        values_[name] = args[++i];
      }
      continue;
    }
    if (next_positional >= positionals.size()) {
      throw UsageError(program_ + ": unexpected argument '" + arg + "' (see " + program_ +
                       " --help)");
    }
    values_[positionals[next_positional++]->name] = arg;
  }
  for (const Spec& s : specs_) {
    if (s.required && !values_.count(s.name)) {
      throw UsageError(program_ + ": missing " +
                       (s.is_positional ? s.name : "--" + s.name + " " + s.metavar) + " (see " +
                       program_ + " --help)");
    }
  }
  return true;
}

std::string CommandLine::help() const {
  std::ostringstream out;
  out << "Usage: " << program_;
  for (const Spec& s : specs_) {
    if (s.is_positional) out << (s.required ? " " + s.name : " [" + s.name + "]");
  }
  out << " [options]\n" << summary_ << "\n\nOptions:\n";
  for (const Spec& s : specs_) {
    std::string left =
        s.is_positional ? "  " + s.name : "  --" + s.name + (s.is_flag ? "" : " " + s.metavar);
    if (left.size() < 28) left.resize(28, ' ');
    out << left << ' ' << s.help;
    if (s.default_value) out << " (default " << *s.default_value << ")";
    if (s.required && !s.is_positional) out << " (required)";
    out << '\n';
  }
  out << "  --help                     show this help and exit\n";
  return out.str();
}

bool CommandLine::takes_value(const std::string& arg) const {
  if (arg.rfind("--", 0) != 0) return false;
  for (const Spec& s : specs_) {
    if ("--" + s.name == arg) return !s.is_flag && !s.is_positional;
  }
  return false;
}

bool CommandLine::has(const std::string& name) const {
  return values_.count(name) > 0 || spec(name).default_value.has_value();
}

std::string CommandLine::get(const std::string& name) const {
  if (const auto it = values_.find(name); it != values_.end()) return it->second;
  const Spec& s = spec(name);
  if (s.default_value) return *s.default_value;
  throw UsageError(program_ + ": missing --" + name);
}

long long CommandLine::get_int(const std::string& name, long long min, long long max) const {
  const std::string text = get(name);
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) {
    throw UsageError(program_ + ": --" + name + " '" + text + "' is not an integer in [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

double CommandLine::get_double(const std::string& name, double min, double max) const {
  const std::string text = get(name);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !(value >= min && value <= max)) {
    std::ostringstream range;
    range << "[" << min << ", " << max << "]";
    throw UsageError(program_ + ": --" + name + " '" + text + "' is not a number in " +
                     range.str());
  }
  return value;
}

bool CommandLine::get_flag(const std::string& name) const {
  spec(name);
  return values_.count(name) > 0;
}

}  // namespace handgrid
