# Tests of the assembly-step recogniser: HMM algorithms worked out by hand, features, grammar and
# assembly log, model files, decoding on simulated subjects, and GHMM as a peer.
handgrid_add_test(handgrid_recognition_tests
  SOURCES
    features_test.cpp
    grammar_and_log_test.cpp
    hmm_algorithms_test.cpp
    mixture_test.cpp
    model_file_test.cpp
    recognition_test_models.cpp
    simulated_decoding_test.cpp
  LIBS handgrid_recognition handgrid_formats handgrid_sim_motion
)

# Its own binary: it replaces the global operator new to count allocations.
handgrid_add_test(handgrid_recognition_allocation_tests
  SOURCES decoder_allocation_test.cpp recognition_test_models.cpp
  LIBS handgrid_recognition handgrid_formats handgrid_sim_motion handgrid_test_counting_new
)

handgrid_add_test(handgrid_recognition_commands_tests SOURCES commands_test.cpp
                  LIBS handgrid_formats handgrid_test_program_run)
# The tool under test must be built before the tests run.
add_dependencies(handgrid_recognition_commands_tests handgrid)

# GHMM (libghmm-dev, scripts/packages/recogniser.txt) links against ATLAS's clapack.
find_library(GHMM_LIBRARY ghmm)
find_path(GHMM_INCLUDE_DIR ghmm/smodel.h)
if(GHMM_LIBRARY AND GHMM_INCLUDE_DIR)
  handgrid_add_test(handgrid_recognition_ghmm_tests
    SOURCES ghmm_peer_test.cpp recognition_test_models.cpp
    LIBS handgrid_recognition ${GHMM_LIBRARY}
  )
  target_include_directories(handgrid_recognition_ghmm_tests SYSTEM PRIVATE ${GHMM_INCLUDE_DIR})
else()
  message(WARNING "GHMM not found: the peer comparison tests are not built "
                  "(scripts/install-deps.sh installs libghmm-dev)")
endif()

if(HANDGRID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(handgrid_recognition_benchmark online_decoding_benchmark.cpp
                 recognition_test_models.cpp)
  handgrid_target_defaults(handgrid_recognition_benchmark)
  target_link_libraries(handgrid_recognition_benchmark PRIVATE handgrid_recognition
                        handgrid_sim_motion benchmark::benchmark benchmark::benchmark_main)
endif()
