# Debian's name for the target architecture, for the package and its tests.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(HANDGRID_DEB_ARCH arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(HANDGRID_DEB_ARCH amd64)
else()
  set(HANDGRID_DEB_ARCH ${CMAKE_SYSTEM_PROCESSOR})
endif()

# handgrid_install_system_files(KIND FILES...): installs files that belong at the system's own
# places when the prefix is /usr (the Debian package, built by cpack with DESTDIR staging), and
# under the prefix otherwise (`cmake --install build --prefix P` for a local or test install).
# The choice is made at install time, so one build serves both. KIND:
#   config   /etc/handgrid             or P/etc/handgrid
#   systemd  /lib/systemd/system       or P/lib/systemd/system
#   udev     /lib/udev/rules.d         or P/lib/udev/rules.d
#   networkd /lib/systemd/network      or P/lib/systemd/network
function(handgrid_install_system_files kind)
  if(kind STREQUAL "config")
    set(system_dir "/etc/handgrid")
    set(prefix_dir "etc/handgrid")
  elseif(kind STREQUAL "systemd")
    set(system_dir "/lib/systemd/system")
    set(prefix_dir "lib/systemd/system")
  elseif(kind STREQUAL "udev")
    set(system_dir "/lib/udev/rules.d")
    set(prefix_dir "lib/udev/rules.d")
  elseif(kind STREQUAL "networkd")
    set(system_dir "/lib/systemd/network")
    set(prefix_dir "lib/systemd/network")
  else()
    message(FATAL_ERROR "handgrid_install_system_files: unknown kind '${kind}'")
  endif()
  set(files "")
  foreach(f IN LISTS ARGN)
    get_filename_component(f "${f}" ABSOLUTE)
    list(APPEND files "${f}")
  endforeach()
  install(CODE "
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(handgrid_dest \"${system_dir}\")
    else()
      set(handgrid_dest \"\${CMAKE_INSTALL_PREFIX}/${prefix_dir}\")
    endif()
    file(INSTALL DESTINATION \"\${handgrid_dest}\" TYPE FILE FILES ${files})
  ")
endfunction()
