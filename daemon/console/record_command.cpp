// `record start`, `record stop` and `record` (status) over the daemon's field recorder.
#include "daemon/console/record_command.hpp"

namespace handgrid::daemon {

ConsoleCommand record_command(FieldRecorder& recorder) {
  return {"record", "record [start|stop]",
          "record both camera streams to recording.directory; no argument: what is recorded", true,
          [&recorder](const std::vector<std::string>& args) {
            if (args.size() == 2 && args[1] == "start") return ConsoleReply{recorder.start(), {}};
            if (args.size() == 2 && args[1] == "stop") return ConsoleReply{recorder.stop(), {}};
            if (args.size() != 1) return ConsoleReply{"usage: record [start|stop]\n", {}};
            const RecordingStatus s = recorder.status();
            if (s.folder.empty()) return ConsoleReply{"not recording\n", {}};
            return ConsoleReply{
                std::string(s.active ? "recording to " : "last recording: ") + s.folder.string() +
                    ", " + std::to_string(s.pairs_written) + " frame pairs, " +
                    std::to_string(s.bytes_written) + " bytes, " + std::to_string(s.dropped) +
                    " dropped, " + std::to_string(s.skipped) + " skipped" +
                    (s.message.empty() ? std::string() : " (" + s.message + ")") + "\n",
                {}};
          }};
}

}  // namespace handgrid::daemon
