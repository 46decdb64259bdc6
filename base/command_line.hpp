// A small declarative parser for `handgrid` subcommands and `handgridd`: every option is declared
// once with its help text, so --help, validation and error messages all come from one table.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace handgrid {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  CommandLine(std::string program, std::string summary);

  // --name VALUE; `metavar` names the value in the help text. An option without default is
  // optional unless `required` is set.
  CommandLine& option(const std::string& name, const std::string& metavar, const std::string& help,
                      std::optional<std::string> default_value = std::nullopt,
                      bool required = false);
  // --name with no value.
  CommandLine& flag(const std::string& name, const std::string& help);
  // A positional argument, in declaration order.
  CommandLine& positional(const std::string& name, const std::string& help, bool required = true);

  // Throws UsageError naming the offending argument. Returns false when --help was given (the
  // help text has then been printed to stdout).
  bool parse(const std::vector<std::string>& args);

  std::string help() const;

  // Whether `arg` is the --name of a declared option that takes a value, so that commands with
  // any number of positionals can tell an option's value from a positional before parse().
  bool takes_value(const std::string& arg) const;

  bool has(const std::string& name) const;
  std::string get(const std::string& name) const;
  long long get_int(const std::string& name, long long min, long long max) const;
  double get_double(const std::string& name, double min, double max) const;
  bool get_flag(const std::string& name) const;

 private:
  struct Spec {
    std::string name;
    std::string metavar;
    std::string help;
    std::optional<std::string> default_value;
    bool required = false;
    bool is_flag = false;
    bool is_positional = false;
  };
  const Spec& spec(const std::string& name) const;

  std::string program_;
  std::string summary_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace handgrid
