# handgrid: the command-line tool.
add_executable(handgrid
  handgrid_main.cpp
  subcommands.cpp
  progress_line.cpp
  commands/simulate.cpp
  commands/simulate_trajectories.cpp
)
handgrid_target_defaults(handgrid)
target_compile_definitions(handgrid PRIVATE HANDGRID_VERSION="${PROJECT_VERSION}")
target_link_libraries(handgrid PRIVATE handgrid_base handgrid_formats handgrid_sim_motion
                      handgrid_sim_render handgrid_tracker)
install(TARGETS handgrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The simulated recording handgridd replays by default, rendered by the tool just built, in the
# same place relative to bin/ as in an installed prefix.
if(HANDGRID_DEFAULT_RECORDING)
  set(HANDGRID_DEFAULT_RECORDING_DIR ${HANDGRID_BUILD_SHARE_DIR}/recordings/sim-default)
  add_custom_command(
    OUTPUT ${HANDGRID_DEFAULT_RECORDING_DIR}/recording.yaml
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${HANDGRID_DEFAULT_RECORDING_DIR}
    COMMAND handgrid simulate --out ${HANDGRID_DEFAULT_RECORDING_DIR} --seconds 12 --seed 1 --jpeg
    DEPENDS handgrid
    COMMENT "Rendering the simulated recording handgridd replays by default"
    VERBATIM)
  add_custom_target(handgrid_default_recording ALL
                    DEPENDS ${HANDGRID_DEFAULT_RECORDING_DIR}/recording.yaml)
  install(DIRECTORY ${HANDGRID_DEFAULT_RECORDING_DIR}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/handgrid/recordings)
endif()
