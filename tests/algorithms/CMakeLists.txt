# Tests of the pure-computation algorithms.
handgrid_add_test(handgrid_tracker_tests
  SOURCES
    tracker_test_scene.cpp
    tracker_grid_geometry_test.cpp
    tracker_skin_occupancy_test.cpp
    tracker_hand_split_test.cpp
    tracker_hand_kalman_test.cpp
    tracker_end_to_end_test.cpp
    tracker_accuracy_metrics_test.cpp
    tracker_skin_photo_test.cpp
    tracker_skin_colours_test.cpp
    tracker_hand_identity_test.cpp
    tracker_hands_meeting_test.cpp
    tracker_forearm_test.cpp
    tracker_refinement_plateau_test.cpp
    tracker_distal_edge_test.cpp
    tracker_candidate_ties_test.cpp
    tracker_fixed_point_test.cpp
    tracker_halved_skin_test.cpp
    tracker_one_camera_test.cpp
  LIBS handgrid_tracker opencv_imgcodecs
)

# Its own binary: it replaces the global operator new to count allocations.
handgrid_add_test(handgrid_tracker_allocation_tests
  SOURCES
    tracker_test_scene.cpp
    tracker_allocation_test.cpp
  LIBS handgrid_tracker handgrid_test_counting_new
)

# Kernel benchmarks (Google Benchmark), built when the library is installed; not run by CTest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(handgrid_tracker_kernels_benchmark
    tracker_test_scene.cpp
    tracker_kernels_benchmark.cpp)
  handgrid_target_defaults(handgrid_tracker_kernels_benchmark)
  target_link_libraries(handgrid_tracker_kernels_benchmark PRIVATE handgrid_tracker
                        benchmark::benchmark)
endif()
