# handgrid: hand tracking and assembly-step recognition for a human-robot workbench.
cmake_minimum_required(VERSION 3.25)
project(handgrid VERSION 0.1.0 DESCRIPTION "Two-camera hand tracking and assembly-step recognition"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)

# Binaries land in <build>/bin and data in <build>/share/handgrid, the same relative layout as an
# installed prefix, so the programs find their data beside themselves in both places.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(HANDGRID_BUILD_SHARE_DIR ${CMAKE_BINARY_DIR}/share/handgrid)

option(HANDGRID_BUILD_TESTS "Build the GoogleTest suite and register it with CTest" ON)
option(HANDGRID_BUILD_BENCHMARKS "Build the Google Benchmark cases" ON)
option(HANDGRID_DEFAULT_RECORDING "Generate the simulated recording the daemon replays by default" ON)

set(HANDGRID_SANITIZERS "" CACHE STRING
    "Comma-separated -fsanitize= list for every target, e.g. address,undefined (the asan preset)")
if(HANDGRID_SANITIZERS)
  add_compile_options(-fsanitize=${HANDGRID_SANITIZERS} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HANDGRID_SANITIZERS})
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d video aruco)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Warnings are errors on our own code only; third-party headers come in as SYSTEM includes.
function(handgrid_target_defaults target)
  # -Wrestrict is off: GCC 12 reports impossible overlaps inside std::string concatenation when
  # optimising (GCC bugs 105329, 105651), which would fail any code that builds a message.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-restrict)
  # The sanitizers' instrumentation makes GCC 12 report uninitialised members inside libstdc++'s
  # own std::regex and std::function; the sanitizers themselves check what this warning guesses.
  if(HANDGRID_SANITIZERS)
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

include(packaging/system_install.cmake)

add_subdirectory(base)
add_subdirectory(algorithms)
add_subdirectory(formats)
add_subdirectory(simulator)
add_subdirectory(drivers)
add_subdirectory(daemon)
add_subdirectory(cli)
add_subdirectory(config)
add_subdirectory(board)
add_subdirectory(systemd)
add_subdirectory(tools)
add_subdirectory(packaging)

if(HANDGRID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
