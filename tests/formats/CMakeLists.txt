handgrid_add_test(handgrid_formats_tests
  SOURCES
    actions_file_test.cpp
    calibration_file_test.cpp
    format_test_support.cpp
    frames_file_test.cpp
    number_text_test.cpp
    recording_reader_test.cpp
    recording_round_trip_test.cpp
    track_file_test.cpp
    trajectory_dataset_test.cpp
    truth_file_test.cpp
    zones_file_test.cpp
  LIBS handgrid_formats
)
