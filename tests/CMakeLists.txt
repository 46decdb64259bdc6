# GoogleTest suites, one executable per area, registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# handgrid_add_test(NAME SOURCES ... LIBS ... [PROPERTIES ...]); PROPERTIES are CTest test
# properties given to every test case of the executable.
function(handgrid_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  handgrid_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HANDGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HANDGRID_BUILD_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${ARG_PROPERTIES})
endfunction()

add_subdirectory(algorithms)
add_subdirectory(formats)
add_subdirectory(simulator)
add_subdirectory(drivers)
add_subdirectory(daemon)
add_subdirectory(cli)
add_subdirectory(tracking)
add_subdirectory(recognition)
add_subdirectory(tree)
add_subdirectory(vm)
add_subdirectory(calibration)
