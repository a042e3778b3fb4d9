# Builds react_c for x86_64 Linux with glibc 2.17 or newer (the release baseline: see README,
# Building), using zig's C/C++ compiler (clang), which links against stubs of that glibc version
# and links its own C++ runtime (libc++, libc++abi) and unwinder statically. zig comes from the
# Python package ziglang (scripts/setup.sh --zig); the wrappers in zig/ run it.
#
#   cmake -S . -B build-release -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/zig-x86_64-linux-gnu.2.17.cmake
#
# cmake/ode.cmake hands this file on to the ODE build. scripts/build_release.sh does it all.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(RC_TOOLCHAIN_ZIG ON)
set(RC_GLIBC_BASELINE 2.17)

set(CMAKE_C_COMPILER ${CMAKE_CURRENT_LIST_DIR}/zig/cc)
set(CMAKE_CXX_COMPILER ${CMAKE_CURRENT_LIST_DIR}/zig/c++)
set(CMAKE_AR ${CMAKE_CURRENT_LIST_DIR}/zig/ar CACHE FILEPATH "zig ar")
set(CMAKE_RANLIB ${CMAKE_CURRENT_LIST_DIR}/zig/ranlib CACHE FILEPATH "zig ranlib")

# Nothing is looked up on the build machine (its /usr/include has glibc 2.36's headers): the
# root below does not exist, so only what zig brings is used (cglm is copied: cmake/cglm.cmake).
set(CMAKE_FIND_ROOT_PATH ${CMAKE_CURRENT_LIST_DIR}/zig/no-sysroot)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
