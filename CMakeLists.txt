cmake_minimum_required(VERSION 3.16)
project(react_c VERSION 0.1.0 LANGUAGES C CXX)

set(RC_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RC_TOP_LEVEL ON)
endif()

option(RC_SYSTEM_ODE "Link the system's ODE (find_package/pkg-config) instead of building it" OFF)
option(RC_ODE_DOUBLE "Build the bundled ODE in double precision (see README: precision)" ON)
option(RC_BUILD_TESTS "Build the tests" ${RC_TOP_LEVEL})
option(RC_BUILD_SAMPLES "Build the samples" ${RC_TOP_LEVEL})
option(RC_BUILD_BENCH "Build the benchmarks" ${RC_TOP_LEVEL})
set(RC_SANITIZE "" CACHE STRING "Sanitizers for the library, ODE and the tests: address (ASan + UBSan), thread (TSan), or empty")
option(RC_WERROR "Treat warnings as errors" ON)
option(RC_STATIC "Build a static libreact_c.a with ODE's objects inside, instead of the shared library (iOS/WebGL-style __Internal linking; the user links the C++ runtime)" OFF)
set(RC_ODE_SOURCE_DIR "" CACHE PATH "ODE 0.16.x source tree (default: .deps/ode-0.16*)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# RC_SANITIZE=ON (the old switch) means address.
if(RC_SANITIZE MATCHES "^(ON|TRUE|YES|1|address)$")
  set(RC_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
elseif(RC_SANITIZE STREQUAL "thread")
  set(RC_SANITIZE_FLAGS -fsanitize=thread -fno-omit-frame-pointer -g)
elseif(RC_SANITIZE AND NOT RC_SANITIZE MATCHES "^(OFF|FALSE|NO|0)$")
  message(FATAL_ERROR "RC_SANITIZE='${RC_SANITIZE}': use address, thread or nothing")
endif()

include(cmake/ode.cmake)

include(cmake/cglm.cmake)

if(MINGW)
  # libgcc, libstdc++ and winpthreads linked in: react_c.dll and the programs need no MinGW DLL
  add_link_options(-static)
endif()
if(WIN32 AND RC_TOP_LEVEL AND NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  # the DLL and every program in one folder (bin/), where Windows looks for a program's DLLs
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

file(GLOB_RECURSE RC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.c)
# The library's objects, compiled once: the shared library is made of them, and the internal
# tests (which call ODE and hidden functions directly) link them with ODE.
add_library(react_c_obj OBJECT ${RC_SOURCES})
target_include_directories(react_c_obj
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${CGLM_INCLUDE_DIR})
target_compile_definitions(react_c_obj PRIVATE RC_BUILDING_LIBRARY ${RC_ODE_DEFINES}
  RC_ODE_VERSION_TEXT="${RC_ODE_VERSION}" RC_ODE_PRECISION_TEXT="${RC_ODE_PRECISION}"
  RC_BUILD_TYPE_TEXT="${CMAKE_BUILD_TYPE}")
target_link_libraries(react_c_obj PRIVATE rc_ode)
add_dependencies(react_c_obj rc_ode_build)

if(RC_STATIC)
  include(cmake/static_library.cmake)
else()
  add_library(react_c SHARED $<TARGET_OBJECTS:react_c_obj>)
  target_link_libraries(react_c PRIVATE rc_ode m)
  set_target_properties(react_c PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    LINKER_LANGUAGE CXX)
  if(WIN32)
    # react_c.dll (not libreact_c.dll with MinGW): the name [DllImport("react_c")] and the
    # Python binding look for
    set_target_properties(react_c PROPERTIES PREFIX "")
  endif()
endif()
target_include_directories(react_c
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(RC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wno-unused-parameter)
  if(RC_WERROR)
    list(APPEND RC_WARNINGS -Werror)
  endif()
  target_compile_options(react_c_obj PRIVATE ${RC_WARNINGS})
  if(RC_STATIC)
    # nothing is linked: the user's program links the archive
  elseif(WIN32)
    # Only rc_* leaves the DLL (the __declspec(dllexport) functions; nothing from the static
    # runtime libraries), and -static (above) links that runtime in.
    target_link_options(react_c PRIVATE -Wl,--exclude-libs,ALL)
  elseif(NOT APPLE)
    # Only rc_* leaves the library; ODE and the C++ runtime stay inside. (zig's toolchain links
    # its own C++ runtime and unwinder statically and knows no -static-libstdc++.)
    target_link_options(react_c PRIVATE
      -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/react_c.map -Wl,--no-undefined)
    if(NOT RC_TOOLCHAIN_ZIG)
      target_link_options(react_c PRIVATE -static-libstdc++ -static-libgcc)
    endif()
    set_property(TARGET react_c APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/react_c.map)
  endif()
endif()
if(RC_SANITIZE_FLAGS)
  target_compile_options(react_c_obj PUBLIC ${RC_SANITIZE_FLAGS})
  target_compile_options(react_c PUBLIC ${RC_SANITIZE_FLAGS})
  target_link_options(react_c PUBLIC ${RC_SANITIZE_FLAGS})
endif()

if(RC_BUILD_TESTS OR RC_BUILD_SAMPLES OR RC_BUILD_BENCH)
  add_subdirectory(scenarios)
  if(NOT WIN32) # rc_eval runs cases in fork()ed processes
    add_subdirectory(tools)
  endif()
endif()
if(RC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RC_BUILD_SAMPLES)
  add_subdirectory(samples/c)
endif()
if(RC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS react_c EXPORT react_c_targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT react_c_targets NAMESPACE react_c:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/react_c)
configure_package_config_file(cmake/react_c-config.cmake.in
  ${PROJECT_BINARY_DIR}/react_c-config.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/react_c)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/react_c-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/react_c-config.cmake ${PROJECT_BINARY_DIR}/react_c-config-version.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/react_c)
# The .pc file finds its prefix from where it lies (${pcfiledir}), so `cmake --install --prefix P`
# anywhere gives a working file; a static build lists what the archive needs besides itself.
file(RELATIVE_PATH RC_PC_TO_PREFIX ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" RC_PC_TO_PREFIX "${RC_PC_TO_PREFIX}")
set(RC_PC_LIBS_EXTRA "")
if(RC_STATIC)
  set(RC_PC_LIBS_EXTRA " ${RC_STATIC_LINK_FLAGS_TEXT}")
endif()
configure_file(cmake/react_c.pc.in ${PROJECT_BINARY_DIR}/react_c.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/react_c.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# The licence and the notices for what is built into the binary, beside it.
install(FILES LICENSE THIRD_PARTY_NOTICES DESTINATION ${CMAKE_INSTALL_DOCDIR})
