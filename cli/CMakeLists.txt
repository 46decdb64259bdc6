# handgrid: the command-line tool.
add_executable(handgrid
  handgrid_main.cpp
  subcommands.cpp
  progress_line.cpp
  commands/simulate.cpp
  commands/simulate_trajectories.cpp
  commands/recording_tracking.cpp
  commands/frame_annotation.cpp
  commands/track.cpp
  commands/evaluate_tracking.cpp
  commands/skin_mask.cpp
  commands/calibrate_skin.cpp
  commands/bench.cpp
  commands/train.cpp
  commands/evaluate.cpp
  commands/decode.cpp
  commands/evaluate_recording.cpp
  commands/track_decoding.cpp
  commands/calibrate.cpp
  commands/calibrate_check.cpp
  commands/calibrate_extrinsics.cpp
  commands/calibrate_inputs.cpp
  commands/calibrate_intrinsics.cpp
  commands/calibrate_simulate.cpp
  commands/cams.cpp
  recognition_data.cpp
  workflow_plot.cpp
)
handgrid_target_defaults(handgrid)
target_compile_definitions(handgrid PRIVATE HANDGRID_VERSION="${PROJECT_VERSION}")
target_link_libraries(handgrid PRIVATE handgrid_base handgrid_formats handgrid_sim_motion
                      handgrid_sim_render handgrid_tracker handgrid_daemon handgrid_calibration
                      handgrid_drivers
                      opencv_video)
install(TARGETS handgrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The recogniser's default grammar, beside the binary in the build tree as in a prefix.
configure_file(${PROJECT_SOURCE_DIR}/models/tower-task.grammar.yaml
               ${HANDGRID_BUILD_SHARE_DIR}/tower-task.grammar.yaml COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/models/tower-task.grammar.yaml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/handgrid)

# The recogniser's default model, trained by the tool just built on 22 simulated subjects (the
# paper's count after exclusions); about 15 s on one core. `handgrid decode` uses it by default.
option(HANDGRID_DEFAULT_MODEL "Train the recogniser's default model at build time" ON)
# A cross build cannot afford to train and render under the emulator, and the data do not depend
# on the CPU: it copies them from a native build's share/handgrid (the aarch64 preset does).
set(HANDGRID_SHARE_FROM "" CACHE PATH
    "share/handgrid of a native build to copy the default model and recording from")
if(HANDGRID_DEFAULT_MODEL)
  set(HANDGRID_TRAINING_DIR ${CMAKE_BINARY_DIR}/recognition-training)
  set(HANDGRID_DEFAULT_MODEL_FILE ${HANDGRID_BUILD_SHARE_DIR}/tower-task.model.yaml)
  if(HANDGRID_SHARE_FROM)
    add_custom_command(
      OUTPUT ${HANDGRID_DEFAULT_MODEL_FILE}
      COMMAND ${CMAKE_COMMAND} -E copy ${HANDGRID_SHARE_FROM}/tower-task.model.yaml
              ${HANDGRID_DEFAULT_MODEL_FILE}
      DEPENDS ${HANDGRID_SHARE_FROM}/tower-task.model.yaml
      COMMENT "Copying the recogniser's default model from ${HANDGRID_SHARE_FROM}"
      VERBATIM)
  else()
    add_custom_command(
      OUTPUT ${HANDGRID_DEFAULT_MODEL_FILE}
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${HANDGRID_TRAINING_DIR}
      COMMAND handgrid simulate-trajectories --out ${HANDGRID_TRAINING_DIR} --subjects 22
              --towers 6 --seed 1
      COMMAND handgrid train ${HANDGRID_TRAINING_DIR} --out ${HANDGRID_DEFAULT_MODEL_FILE}
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${HANDGRID_TRAINING_DIR}
      DEPENDS handgrid ${PROJECT_SOURCE_DIR}/models/tower-task.grammar.yaml
      COMMENT "Training the recogniser's default model on simulated trajectories"
      VERBATIM)
  endif()
  add_custom_target(handgrid_default_model ALL DEPENDS ${HANDGRID_DEFAULT_MODEL_FILE})
  install(FILES ${HANDGRID_DEFAULT_MODEL_FILE} DESTINATION ${CMAKE_INSTALL_DATADIR}/handgrid)
endif()

# The simulated recording handgridd replays by default, rendered by the tool just built, in the
# same place relative to bin/ as in an installed prefix.
if(HANDGRID_DEFAULT_RECORDING)
  set(HANDGRID_DEFAULT_RECORDING_DIR ${HANDGRID_BUILD_SHARE_DIR}/recordings/sim-default)
  if(HANDGRID_SHARE_FROM)
    add_custom_command(
      OUTPUT ${HANDGRID_DEFAULT_RECORDING_DIR}/recording.yaml
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${HANDGRID_DEFAULT_RECORDING_DIR}
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${HANDGRID_SHARE_FROM}/recordings/sim-default
              ${HANDGRID_DEFAULT_RECORDING_DIR}
      DEPENDS ${HANDGRID_SHARE_FROM}/recordings/sim-default/recording.yaml
      COMMENT "Copying the default simulated recording from ${HANDGRID_SHARE_FROM}"
      VERBATIM)
  else()
    add_custom_command(
      OUTPUT ${HANDGRID_DEFAULT_RECORDING_DIR}/recording.yaml
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${HANDGRID_DEFAULT_RECORDING_DIR}
      COMMAND handgrid simulate --out ${HANDGRID_DEFAULT_RECORDING_DIR} --seconds 12 --seed 1
              --jpeg
      DEPENDS handgrid
      COMMENT "Rendering the simulated recording handgridd replays by default"
      VERBATIM)
  endif()
  add_custom_target(handgrid_default_recording ALL
                    DEPENDS ${HANDGRID_DEFAULT_RECORDING_DIR}/recording.yaml)
  install(DIRECTORY ${HANDGRID_DEFAULT_RECORDING_DIR}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/handgrid/recordings)
endif()
