# Status lights on GPIO lines: the pure pattern table, the StatusLights driver, and the libgpiod
# back end. libgpiod 1.x (Debian 12) and 2.x (Debian 13) have incompatible APIs; the back end's
# source is picked here from the version pkg-config reports.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)
if(LIBGPIOD_VERSION VERSION_GREATER_EQUAL 2)
  set(gpiod_lines_source gpiod_lines_v2.cpp)
else()
  set(gpiod_lines_source gpiod_lines_v1.cpp)
endif()
message(STATUS "Status lights: libgpiod ${LIBGPIOD_VERSION}, ${gpiod_lines_source}")

add_library(handgrid_drivers_gpio
  light_pattern.cpp
  gpio_lines.cpp
  status_lights_config.cpp
  status_lights.cpp
  gpiod_messages.cpp
  ${gpiod_lines_source}
)
handgrid_target_defaults(handgrid_drivers_gpio)
target_link_libraries(handgrid_drivers_gpio PUBLIC Threads::Threads PRIVATE PkgConfig::LIBGPIOD)
