# The tracker's vector kernels against their scalar definitions. Built in every build: natively
# they check the SSE2 rows, in the aarch64 build (ctest under qemu-aarch64) the NEON rows.
handgrid_add_test(handgrid_simd_rows_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/algorithms/tracker_test_scene.cpp
    neon_rows_test.cpp
  LIBS handgrid_tracker
)
