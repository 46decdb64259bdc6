# Small shared helpers for the programs (command line, paths); no device or algorithm code.
add_library(handgrid_base command_line.cpp install_paths.cpp)
handgrid_target_defaults(handgrid_base)
