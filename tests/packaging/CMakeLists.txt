# The Debian package, built once by cpack from this build (fixture), then checked: control
# fields, layout, an install into a throw-away root (native builds), and lintian.
set(HANDGRID_TEST_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/package)
add_test(NAME Package.Build
         COMMAND sh -c "rm -rf '${HANDGRID_TEST_PACKAGE_DIR}' && mkdir -p '${HANDGRID_TEST_PACKAGE_DIR}' && cpack --config '${PROJECT_BINARY_DIR}/CPackConfig.cmake' -B '${HANDGRID_TEST_PACKAGE_DIR}' > '${HANDGRID_TEST_PACKAGE_DIR}/cpack.log' 2>&1 || { cat '${HANDGRID_TEST_PACKAGE_DIR}/cpack.log'; exit 1; }")
set_tests_properties(Package.Build PROPERTIES FIXTURES_SETUP deb_package TIMEOUT 600)

# The checks run on the host (dpkg, lintian), so in a cross build they are host programs too.
add_executable(handgrid_package_tests deb_package_test.cpp)
handgrid_target_defaults(handgrid_package_tests)
target_link_libraries(handgrid_package_tests PRIVATE handgrid_test_program_run GTest::gtest GTest::gtest_main)
target_compile_definitions(handgrid_package_tests PRIVATE
  HANDGRID_TEST_PACKAGE_DIR="${HANDGRID_TEST_PACKAGE_DIR}"
  HANDGRID_DEB_ARCH="${HANDGRID_DEB_ARCH}"
  HANDGRID_VERSION="${PROJECT_VERSION}"
  HANDGRID_NATIVE_BUILD=$<NOT:$<BOOL:${CMAKE_CROSSCOMPILING}>>)
gtest_discover_tests(handgrid_package_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED deb_package TIMEOUT 600)

handgrid_add_test(handgrid_systemd_unit_tests SOURCES systemd_unit_test.cpp
                  LIBS handgrid_test_program_run)
add_dependencies(handgrid_systemd_unit_tests handgridd)
