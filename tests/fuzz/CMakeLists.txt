# Fuzzing the console's parser. The corpus replay runs in every build (CTest); the libFuzzer
# binary itself needs clang and is built on request:
#   cmake --build build/release --target handgrid_console_fuzzer
#   build/release/bin/handgrid_console_fuzzer -max_total_time=60 tests/fuzz/corpus/console
# (new inputs it keeps are written into the corpus folder: commit the interesting ones).
handgrid_add_test(handgrid_console_corpus_tests
  SOURCES console_corpus_test.cpp console_fuzz_target.cpp
  LIBS handgrid_daemon)

find_program(HANDGRID_CLANGXX NAMES clang++-14 clang++)
if(HANDGRID_CLANGXX AND NOT CMAKE_CROSSCOMPILING)
  set(fuzz_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/console_fuzz_target.cpp
    ${PROJECT_SOURCE_DIR}/daemon/console/line_editor.cpp
    ${PROJECT_SOURCE_DIR}/daemon/console/command_interpreter.cpp)
  add_custom_command(OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/handgrid_console_fuzzer
    COMMAND ${HANDGRID_CLANGXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined
            -I${PROJECT_SOURCE_DIR} ${fuzz_sources}
            -o ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/handgrid_console_fuzzer
    DEPENDS ${fuzz_sources}
    COMMENT "Building the console fuzzer with clang (libFuzzer)"
    VERBATIM)
  add_custom_target(handgrid_console_fuzzer
    DEPENDS ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/handgrid_console_fuzzer)
endif()
