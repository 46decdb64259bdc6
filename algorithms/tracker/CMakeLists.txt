# Occupancy-grid hand tracker (paper section III): the float reference and the integer path
# beside it. Pure computation.
add_library(handgrid_tracker STATIC
  grid_spec.cpp
  scale_space.cpp
  screen_rectangles.cpp
  skin_model.cpp
  skin_calibration.cpp
  occupancy_likelihood.cpp
  skin_lookup.cpp
  image_format.cpp
  halved_skin_rows.cpp
  halved_skin_rows_scalar.cpp
  halved_skin_lookup.cpp
  integer_kernels.cpp
  occupancy_likelihood_q16.cpp
  hand_candidates.cpp
  sub_cell_refinement.cpp
  hand_kalman.cpp
  hand_track.cpp
  one_camera_search.cpp
  hand_tracker.cpp
  tracking_accuracy.cpp
  ${PROJECT_SOURCE_DIR}/algorithms/geometry/triangulation.cpp
)
handgrid_target_defaults(handgrid_tracker)
# The SSSE3 BGR row, the AVX2 rows and the AVX-512 BGR row are compiled for their instruction sets
# alone and chosen at run time (x86-64's baseline is SSE2).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(handgrid_tracker PRIVATE halved_skin_rows_ssse3.cpp halved_skin_rows_avx2.cpp
                                          halved_skin_rows_avx512.cpp)
  set_source_files_properties(halved_skin_rows_ssse3.cpp PROPERTIES COMPILE_OPTIONS -mssse3)
  set_source_files_properties(halved_skin_rows_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
  set_source_files_properties(halved_skin_rows_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512bw;-mavx512vl;-mavx512vbmi;-mbmi2")
endif()
# NEON integral rows and skin fractions: every AArch64 core has NEON; other targets build the
# portable definitions alone.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  target_sources(handgrid_tracker PRIVATE integer_kernels_neon.cpp)
endif()
target_link_libraries(handgrid_tracker PUBLIC handgrid_algorithms opencv_imgproc opencv_calib3d
                      Eigen3::Eigen)
