# The vector kernels against their scalar definitions. Built in every build: natively they check
# the SSE2 rows and the portable integer kernels, in the aarch64 build (ctest under qemu-aarch64)
# the NEON rows and kernels.
handgrid_add_test(handgrid_simd_rows_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/algorithms/tracker_test_scene.cpp
    neon_rows_test.cpp
    integer_kernels_test.cpp
    emission_scores_test.cpp
    hand_cube_projection_test.cpp
  LIBS handgrid_tracker handgrid_recognition
)
