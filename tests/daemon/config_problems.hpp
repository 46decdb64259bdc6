// The configuration tests' view of a YAML text: the validation report it gets, as the field
// engineer reads it.
#pragma once

#include "daemon/config/daemon_config.hpp"

#include <string>

namespace handgrid::daemon::test {

// Every problem parse_config finds in `yaml` (as if read from site/handgrid.yaml), or "" if none.
inline std::string problems_of(const std::string& yaml) {
  try {
    parse_config(yaml, "site/handgrid.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace handgrid::daemon::test
