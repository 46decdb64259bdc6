// The console's `record start|stop`: field recording of both camera streams (FieldRecorder).
#pragma once

#include "daemon/console/command_interpreter.hpp"
#include "daemon/recording/field_recorder.hpp"

namespace handgrid::daemon {

// A command that changes state, so the interpreter asks for `unlock` first; without an
// argument it reports the current or last recording.
ConsoleCommand record_command(FieldRecorder& recorder);

}  // namespace handgrid::daemon
