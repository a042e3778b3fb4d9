# Cross-builds react_c.dll for 64-bit Windows with MinGW-w64 (Debian: the mingw-w64 packages;
# scripts/setup.sh --windows installs them). The posix thread model is asked for by name: its
# libstdc++ and libgcc use winpthreads, which the library links statically (nothing but Windows
# system DLLs is needed beside react_c.dll). cmake/ode.cmake hands this file on to the ODE build.
#
#   cmake -S . -B build-mingw -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/mingw-w64-x86_64.cmake
#
# When wine is installed, it is the emulator CTest runs the test programs with.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(RC_MINGW_TRIPLE x86_64-w64-mingw32)

find_program(CMAKE_C_COMPILER NAMES ${RC_MINGW_TRIPLE}-gcc-posix ${RC_MINGW_TRIPLE}-gcc)
find_program(CMAKE_CXX_COMPILER NAMES ${RC_MINGW_TRIPLE}-g++-posix ${RC_MINGW_TRIPLE}-g++)
if(NOT CMAKE_C_COMPILER OR NOT CMAKE_CXX_COMPILER)
  message(FATAL_ERROR "${RC_MINGW_TRIPLE}-gcc/g++ not found: bash scripts/setup.sh --windows")
endif()
find_program(CMAKE_RC_COMPILER NAMES ${RC_MINGW_TRIPLE}-windres)

# Headers and libraries come from the MinGW tree only, never from the build machine's /usr.
set(CMAKE_FIND_ROOT_PATH /usr/${RC_MINGW_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  find_program(RC_WINE NAMES wine wine64)
  if(RC_WINE)
    set(CMAKE_CROSSCOMPILING_EMULATOR ${RC_WINE})
  endif()
endif()
