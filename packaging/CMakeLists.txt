# The Debian package: `cpack --config build/<preset>/CPackConfig.cmake` (or `cmake --build
# build/<preset> --target package`) writes handgrid_<version>_<arch>.deb into the build folder.
# Everything comes from the install rules, staged with DESTDIR under the /usr prefix, so the
# configuration, the unit and the udev rules land at /etc and /lib (packaging/system_install.cmake).

# Copyright and changelog where Debian policy wants them; the changelog compressed as dpkg does.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/debian/copyright
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handgrid)
set(handgrid_changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${handgrid_changelog}
  COMMAND gzip -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${handgrid_changelog}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog VERBATIM)
add_custom_target(handgrid_deb_changelog ALL DEPENDS ${handgrid_changelog})
install(FILES ${handgrid_changelog} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handgrid)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME handgrid)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "handgrid maintainers <maintainers@handgrid.dev>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "two-camera hand tracking and assembly-step recognition")
set(CPACK_PACKAGE_DESCRIPTION "handgridd tracks both hands of a worker at a human-robot \
workbench with two USB cameras, recognises the assembly step being done, and reports both to \
the robot controller over Modbus and CAN, with status lights on GPIO.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${HANDGRID_DEB_ARCH})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)
set(CPACK_STRIP_FILES ON)
# Named rather than found by dpkg-shlibdeps, which cannot read a cross sysroot: the Debian 12
# runtime packages of what CMake links (the same on amd64 and arm64).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6 (>= 2.36), libstdc++6 (>= 12), libgcc-s1, libopencv-core406, libopencv-imgproc406, \
libopencv-imgcodecs406, libopencv-calib3d406, libopencv-video406, libyaml-cpp0.7, adduser")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/conffiles
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/postinst
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
