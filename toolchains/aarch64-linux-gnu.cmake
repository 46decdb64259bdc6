# Cross build for 64-bit ARM boards (Raspberry Pi 4/5 class, Cortex-A72/A76, Debian 12 based).
# Compilers: Debian's crossbuild-essential-arm64. Libraries: the sysroot that
# scripts/build-arm64-sysroot.sh unpacks from Debian 12's arm64 packages. Tests: ctest runs every
# aarch64 test binary under qemu-aarch64 (Debian's qemu-user), through CMAKE_CROSSCOMPILING_EMULATOR.
#
# Cache variables an integrator may set:
#   HANDGRID_ARM64_SYSROOT  the sysroot (default: <source>/build/arm64-sysroot)
#   HANDGRID_ARM_CPU        -mcpu value (default cortex-a72: runs on the Pi 4 and the Pi 5)
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(HANDGRID_ARM64_SYSROOT "${CMAKE_CURRENT_LIST_DIR}/../build/arm64-sysroot"
    CACHE PATH "Sysroot of Debian 12 arm64 packages (scripts/build-arm64-sysroot.sh)")
set(HANDGRID_ARM_CPU "cortex-a72" CACHE STRING "Target CPU for -mcpu")
# try_compile projects re-read this file without the cache: hand them the two values.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES HANDGRID_ARM64_SYSROOT HANDGRID_ARM_CPU)
get_filename_component(HANDGRID_ARM64_SYSROOT "${HANDGRID_ARM64_SYSROOT}" ABSOLUTE)
if(NOT EXISTS "${HANDGRID_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu")
  message(FATAL_ERROR "No arm64 sysroot at ${HANDGRID_ARM64_SYSROOT}: run "
                      "scripts/build-arm64-sysroot.sh --out ${HANDGRID_ARM64_SYSROOT} first")
endif()

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_SYSROOT "${HANDGRID_ARM64_SYSROOT}")
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_C_FLAGS_INIT "-mcpu=${HANDGRID_ARM_CPU}")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=${HANDGRID_ARM_CPU}")

set(CMAKE_FIND_ROOT_PATH "${HANDGRID_ARM64_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config must read the sysroot's .pc files, never the host's.
set(ENV{PKG_CONFIG_DIR} "")
set(ENV{PKG_CONFIG_LIBDIR}
    "${HANDGRID_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${HANDGRID_ARM64_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${HANDGRID_ARM64_SYSROOT}")

# The sysroot has no ld.so.cache, so the emulated loader is told where Debian's multiarch
# libraries and the BLAS/LAPACK providers live (paths inside the sysroot, which -L prefixes).
set(CMAKE_CROSSCOMPILING_EMULATOR
    qemu-aarch64 -L "${HANDGRID_ARM64_SYSROOT}" -E
    "LD_LIBRARY_PATH=/usr/lib/aarch64-linux-gnu:/usr/lib/aarch64-linux-gnu/atlas:/usr/lib/aarch64-linux-gnu/blas:/usr/lib/aarch64-linux-gnu/lapack")
