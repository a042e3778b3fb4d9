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
option(RC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(RC_WERROR "Treat warnings as errors" ON)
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

include(cmake/ode.cmake)

find_path(CGLM_INCLUDE_DIR cglm/cglm.h REQUIRED)

file(GLOB_RECURSE RC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.c)
add_library(react_c SHARED ${RC_SOURCES})
target_include_directories(react_c
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${CGLM_INCLUDE_DIR})
target_compile_definitions(react_c PRIVATE RC_BUILDING_LIBRARY ${RC_ODE_DEFINES})
target_link_libraries(react_c PRIVATE rc_ode m)
set_target_properties(react_c PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINKER_LANGUAGE CXX)

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(RC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wno-unused-parameter)
  if(RC_WERROR)
    list(APPEND RC_WARNINGS -Werror)
  endif()
  target_compile_options(react_c PRIVATE ${RC_WARNINGS})
  if(NOT APPLE)
    # Only rc_* leaves the library; ODE and the C++ runtime stay inside.
    target_link_options(react_c PRIVATE
      -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/react_c.map
      -Wl,--no-undefined -static-libstdc++ -static-libgcc)
    set_property(TARGET react_c APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/react_c.map)
  endif()
endif()
if(RC_SANITIZE)
  target_compile_options(react_c PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(react_c PUBLIC -fsanitize=address,undefined)
endif()

# Version text and build info compiled in.
target_compile_definitions(react_c PRIVATE
  RC_ODE_VERSION_TEXT="${RC_ODE_VERSION}" RC_ODE_PRECISION_TEXT="${RC_ODE_PRECISION}"
  RC_BUILD_TYPE_TEXT="${CMAKE_BUILD_TYPE}")

if(RC_BUILD_TESTS OR RC_BUILD_SAMPLES OR RC_BUILD_BENCH)
  add_subdirectory(scenarios)
  add_subdirectory(tools)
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
configure_file(cmake/react_c.pc.in ${PROJECT_BINARY_DIR}/react_c.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/react_c.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
