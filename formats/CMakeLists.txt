# Readers and writers of the file formats in formats.md. Readers reject malformed input with a
# FormatError naming file, line and expectation. Depends on algorithms/ for the shared types.
add_library(handgrid_formats STATIC
  actions_file.cpp
  calibration_file.cpp
  csv_line.cpp
  csv_table.cpp
  format_error.cpp
  frames_file.cpp
  grammar_file.cpp
  model_file.cpp
  number_text.cpp
  recording.cpp
  recording_info_file.cpp
  skin_model_file.cpp
  text_file.cpp
  track_file.cpp
  trajectory_dataset.cpp
  truth_file.cpp
  yaml_fields.cpp
  zones_file.cpp
)
handgrid_target_defaults(handgrid_formats)
target_link_libraries(handgrid_formats PUBLIC handgrid_algorithms opencv_core opencv_imgcodecs
                      yaml-cpp)
# Model and grammar files (model_file.cpp, grammar_file.cpp) hold the recogniser's types.
target_link_libraries(handgrid_formats PUBLIC handgrid_recognition)
# Skin model files (skin_model_file.cpp) hold the tracker's histogram.
target_link_libraries(handgrid_formats PUBLIC handgrid_tracker)
