# Tests against real kernel drivers (vcan, gpio-sim, vivid, v4l2loopback), run inside a QEMU VM
# because the build machines' kernels have none of them (README.md). Fixtures: vm.image builds
# the initramfs and modules into ${vm_cache}, vm.suite boots the VM once and runs every case of
# every binary below; each case is then its own CTest test that reports its in-VM result.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)

set(vm_cache ${CMAKE_CURRENT_BINARY_DIR}/cache)
set(vm_results ${CMAKE_CURRENT_BINARY_DIR}/results)
set(vm_binaries "")

# handgrid_add_vm_test(NAME SOURCES ... LIBS ...): a GoogleTest binary that runs inside the VM.
function(handgrid_add_vm_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  handgrid_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES
    CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_SOURCE_DIR}/vm-result.sh;${vm_results}")
  gtest_discover_tests(${name} TEST_PREFIX vm. DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS vm FIXTURES_REQUIRED handgrid_vm_suite TIMEOUT 30)
  set(vm_binaries ${vm_binaries} $<TARGET_FILE:${name}> PARENT_SCOPE)
endfunction()

handgrid_add_vm_test(handgrid_vm_can_tests SOURCES can_raw_socket_test.cpp)
# The CAN output (drivers/can) on vcan0/vcan1: frames, commands, a full queue, error frames,
# interfaces going down and coming back.
handgrid_add_vm_test(handgrid_vm_can_output_tests SOURCES can_output_test.cpp vcan_link.cpp
  LIBS handgrid_can)
handgrid_add_vm_test(handgrid_vm_gpio_tests SOURCES gpio_line_test.cpp gpio_sim_pin.cpp
  LIBS PkgConfig::LIBGPIOD)
handgrid_add_vm_test(handgrid_vm_status_lights_tests
  SOURCES status_lights_test.cpp sim_pin_recording.cpp gpio_sim_pin.cpp
  LIBS handgrid_drivers_gpio)
handgrid_add_vm_test(handgrid_vm_v4l2_tests
  SOURCES vivid_capture_test.cpp loopback_capture_test.cpp recording_loopback_test.cpp
          recording_feeder.cpp v4l2_device.cpp
  LIBS handgrid_formats opencv_imgproc)
# The simulated recording the loopback camera plays: the one tests/cli's fixture renders.
target_compile_definitions(handgrid_vm_v4l2_tests PRIVATE
  HANDGRID_VM_RECORDING="${PROJECT_BINARY_DIR}/tests/cli/programs-recording")
# The V4L2 camera back end on vivid and v4l2loopback, and the tracker on what it captures.
handgrid_add_vm_test(handgrid_vm_camera_tests
  SOURCES vivid_camera_test.cpp mjpeg_loopback_test.cpp recording_tracking_test.cpp
          recording_feeder.cpp v4l2_device.cpp
  LIBS handgrid_drivers handgrid_tracker handgrid_formats opencv_imgcodecs opencv_imgproc)
target_compile_definitions(handgrid_vm_camera_tests PRIVATE
  HANDGRID_VM_RECORDING="${PROJECT_BINARY_DIR}/tests/cli/programs-recording"
  HANDGRID_TOOL="$<TARGET_FILE:handgrid>")
add_dependencies(handgrid_vm_camera_tests handgrid)

# ENOSPC from VIDIOC_STREAMON, as a full USB 2 bus gives, injected at the ioctl boundary under the
# real V4L2 back end on vivid; its own binary, since it replaces ioctl() for the whole process.
handgrid_add_vm_test(handgrid_vm_usb_bandwidth_tests
  SOURCES usb_bandwidth_test.cpp v4l2_device.cpp
  LIBS handgrid_drivers)

# handgridd itself on the embedded replay with CAN on vcan0 and the lights on gpio-sim.
handgrid_add_vm_test(handgrid_vm_daemon_outputs_tests
  SOURCES daemon_outputs_test.cpp sim_pin_recording.cpp gpio_sim_pin.cpp)
target_compile_definitions(handgrid_vm_daemon_outputs_tests PRIVATE
  HANDGRID_DAEMON="$<TARGET_FILE:handgridd>")
add_dependencies(handgrid_vm_daemon_outputs_tests handgridd)

add_test(NAME vm.image
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-image.sh --cache ${vm_cache})
set_tests_properties(vm.image PROPERTIES
  LABELS vm FIXTURES_SETUP handgrid_vm_image TIMEOUT 900 PROCESSORS 2)

# The VM's two CPUs take both cores: PROCESSORS keeps ctest -j2 from running anything beside it.
add_test(NAME vm.suite
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-vm.sh --cache ${vm_cache} --results ${vm_results}
          --timeout 660 ${vm_binaries})
set_tests_properties(vm.suite PROPERTIES
  LABELS vm FIXTURES_REQUIRED "handgrid_vm_image;programs_recording"
  FIXTURES_SETUP handgrid_vm_suite
  TIMEOUT 720 PROCESSORS 2)
