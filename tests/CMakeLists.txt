# GoogleTest suites, one executable per area, registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that start our programs find them in HANDGRID_BIN_DIR. In a cross build that is a folder
# of wrappers running each program under the emulator, so the same tests run on the host.
if(CMAKE_CROSSCOMPILING)
  set(HANDGRID_TEST_BIN_DIR ${PROJECT_BINARY_DIR}/emulated-bin)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "\" \"" emulator_words)
  foreach(program handgrid handgridd)
    file(GENERATE OUTPUT ${HANDGRID_TEST_BIN_DIR}/${program}
         CONTENT "#!/bin/sh\nexec \"${emulator_words}\" \"$<TARGET_FILE:${program}>\" \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                          WORLD_READ WORLD_EXECUTE)
  endforeach()
  # Runs any aarch64 program given as its first argument (e.g. an installed copy) the same way.
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/emulated-run
       CONTENT "#!/bin/sh\nexec \"${emulator_words}\" \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                        WORLD_READ WORLD_EXECUTE)
  set(HANDGRID_TEST_RUN_PREFIX "${PROJECT_BINARY_DIR}/emulated-run ")
  # Rendering a recording under the emulator takes many minutes, and the recordings only feed
  # the tests, so their fixtures render with a native build's handgrid when one is named (the
  # aarch64 preset names build/release, which also provides HANDGRID_SHARE_FROM).
  set(HANDGRID_NATIVE_BIN_DIR "" CACHE PATH
      "bin folder of a native build whose handgrid renders the tests' simulated recordings")
  if(HANDGRID_NATIVE_BIN_DIR)
    set(HANDGRID_TEST_SIMULATOR ${HANDGRID_NATIVE_BIN_DIR}/handgrid)
  else()
    set(HANDGRID_TEST_SIMULATOR ${HANDGRID_TEST_BIN_DIR}/handgrid)
  endif()
else()
  set(HANDGRID_TEST_BIN_DIR ${PROJECT_BINARY_DIR}/bin)
  set(HANDGRID_TEST_RUN_PREFIX "")
  set(HANDGRID_TEST_SIMULATOR ${HANDGRID_TEST_BIN_DIR}/handgrid)
endif()

# handgrid_add_test(NAME SOURCES ... LIBS ... [PROPERTIES ...]); PROPERTIES are CTest test
# properties given to every test case of the executable.
function(handgrid_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  handgrid_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HANDGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HANDGRID_BUILD_DIR="${PROJECT_BINARY_DIR}"
    HANDGRID_BIN_DIR="${HANDGRID_TEST_BIN_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${ARG_PROPERTIES})
endfunction()

add_subdirectory(support)
add_subdirectory(algorithms)
add_subdirectory(formats)
add_subdirectory(simulator)
add_subdirectory(drivers)
add_subdirectory(cameras)
add_subdirectory(daemon)
add_subdirectory(cli)
add_subdirectory(tracking)
add_subdirectory(tracker)
add_subdirectory(recognition)
add_subdirectory(tree)
add_subdirectory(calibration)
add_subdirectory(packaging)
add_subdirectory(fuzz)
add_subdirectory(arm64)
# The test VM boots the host's x86-64 kernel; a cross build's binaries cannot run in it.
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(vm)
endif()
