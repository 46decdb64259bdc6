// libFuzzer target: arbitrary bytes, as a serial line delivers them, through the console's line
// editor and command interpreter, with commands of every kind registered. Nothing may crash,
// hang, or grow without bound (the editor's line limit is asserted).
#include "daemon/console/command_interpreter.hpp"
#include "daemon/console/line_editor.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handgrid::daemon;
  CommandInterpreter interpreter("1234");
  interpreter.add({"status", "status", "state", false, [](const std::vector<std::string>& args) {
                     return ConsoleReply{std::to_string(args.size()) + "\n", {}};
                   }});
  interpreter.add({"reset", "reset", "reset", true, [](const std::vector<std::string>&) {
                     return ConsoleReply{"reset\n", {}};
                   }});
  interpreter.add({"hands", "hands", "stream", false, [](const std::vector<std::string>&) {
                     ConsoleReply r;
                     r.stream = [] { return std::string("x\n"); };
                     return r;
                   }});
  LineEditor editor;
  for (std::size_t i = 0; i < size; ++i) {
    const LineEditor::Result r = editor.feed(data[i]);
    if (editor.buffer().size() > LineEditor::kMaxLine) std::abort();
    if (editor.cursor() > editor.buffer().size()) std::abort();
    if (r.line) {
      const ConsoleReply reply = interpreter.execute(*r.line);
      if (reply.stream) reply.stream();
    }
  }
  return 0;
}
