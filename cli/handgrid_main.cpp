// handgrid: the integrator's command-line tool. `handgrid SUBCOMMAND --help` explains each one.
#include "base/command_line.hpp"
#include "cli/subcommand.hpp"
#include "formats/format_error.hpp"

#include <iostream>
#include <string_view>

namespace {

void print_usage(std::ostream& out) {
  out << "Usage: handgrid SUBCOMMAND [options]\n"
         "Tools for the handgrid hand-tracking appliance: simulation, tracking, training.\n\n"
         "Subcommands:\n";
  for (const auto& s : handgrid::cli::subcommands()) {
    std::string name = s.name;
    name.resize(24, ' ');
    out << "  " << name << s.summary << "\n";
  }
  out << "  version                 print the version\n\n"
         "Run `handgrid SUBCOMMAND --help` for the options of one subcommand.\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string_view command = args[0];
  if (command == "-h" || command == "--help" || command == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (command == "version" || command == "--version") {
    std::cout << "handgrid " << HANDGRID_VERSION << "\n";
    return 0;
  }
  for (const auto& s : handgrid::cli::subcommands()) {
    if (command != s.name) continue;
    try {
      return s.run(handgrid::cli::Arguments(args.begin() + 1, args.end()));
    } catch (const handgrid::UsageError& e) {
      std::cerr << e.what() << "\n";
      return 2;
    } catch (const handgrid::formats::FormatError& e) {
      std::cerr << "handgrid " << s.name << ": " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "handgrid " << s.name << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "handgrid: unknown subcommand '" << command << "'\n\n";
  print_usage(std::cerr);
  return 2;
}
