# Tests of the pure-computation algorithms.
handgrid_add_test(handgrid_tracker_tests
  SOURCES
    tracker_test_scene.cpp
    tracker_grid_geometry_test.cpp
    tracker_skin_occupancy_test.cpp
    tracker_hand_split_test.cpp
    tracker_hand_kalman_test.cpp
    tracker_end_to_end_test.cpp
  LIBS handgrid_tracker
)
