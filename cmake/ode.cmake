# ODE, contained: built from source as a static, position-independent library with hidden
# symbols (ExternalProject keeps ODE's own options and install rules out of our build), or the
# system's ODE with RC_SYSTEM_ODE=ON. Defines the target rc_ode, RC_ODE_DEFINES, RC_ODE_VERSION,
# RC_ODE_PRECISION.
if(RC_SYSTEM_ODE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
  add_library(rc_ode INTERFACE)
  target_link_libraries(rc_ode INTERFACE PkgConfig::ODE)
  set(RC_ODE_VERSION "${ODE_VERSION} (system)")
  if(ODE_CFLAGS MATCHES "dDOUBLE")
    set(RC_ODE_PRECISION double)
    set(RC_ODE_DEFINES dDOUBLE)
  else()
    set(RC_ODE_PRECISION single)
    set(RC_ODE_DEFINES dSINGLE)
  endif()
  return()
endif()

if(NOT RC_ODE_SOURCE_DIR)
  file(GLOB _rc_ode_candidates LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/.deps/ode-0.16*)
  if(DEFINED ENV{RC_DEPS_DIR})
    file(GLOB _rc_ode_env LIST_DIRECTORIES true $ENV{RC_DEPS_DIR}/ode-0.16*)
    list(PREPEND _rc_ode_candidates ${_rc_ode_env})
  endif()
  list(LENGTH _rc_ode_candidates _n)
  if(_n EQUAL 0)
    message(FATAL_ERROR "ODE 0.16.x source not found: run scripts/setup.sh, or set RC_ODE_SOURCE_DIR")
  endif()
  list(GET _rc_ode_candidates 0 _rc_ode_dir)
  set(RC_ODE_SOURCE_DIR ${_rc_ode_dir} CACHE PATH "ODE 0.16.x source tree" FORCE)
endif()
get_filename_component(RC_ODE_VERSION ${RC_ODE_SOURCE_DIR} NAME)
string(REPLACE "ode-" "" RC_ODE_VERSION ${RC_ODE_VERSION})

# The build compiles a patched copy of the source (cmake/patch_ode.cmake says what and why).
include(${CMAKE_CURRENT_LIST_DIR}/patch_ode.cmake)
set(_rc_ode_src ${PROJECT_BINARY_DIR}/ode-src)
rc_patch_ode(${RC_ODE_SOURCE_DIR} ${_rc_ode_src})
# A change of the patch (or of the source) builds ODE afresh in a folder of its own.
file(SHA256 ${CMAKE_CURRENT_LIST_DIR}/patch_ode.cmake _rc_ode_hash)
string(SHA256 _rc_ode_hash "${_rc_ode_hash} ${RC_ODE_SOURCE_DIR}")
string(SUBSTRING ${_rc_ode_hash} 0 10 _rc_ode_hash)
set(_rc_ode_work ${PROJECT_BINARY_DIR}/ode-${_rc_ode_hash})

if(RC_ODE_DOUBLE)
  set(RC_ODE_PRECISION double)
  set(RC_ODE_DEFINES dDOUBLE)
else()
  set(RC_ODE_PRECISION single)
  set(RC_ODE_DEFINES dSINGLE)
endif()

include(ExternalProject)
set(_rc_ode_prefix ${PROJECT_BINARY_DIR}/ode)
if(RC_ODE_DOUBLE)
  set(_rc_ode_double ON)
else()
  set(_rc_ode_double OFF)
endif()
# Sanitizer builds instrument ODE too, and keep its internal assertions (they report through
# our handlers and fail the step instead of aborting).
set(_rc_ode_build_type Release)
set(_rc_ode_flags "")
if(RC_SANITIZE_FLAGS)
  set(_rc_ode_build_type Debug)
  string(REPLACE ";" " " _rc_ode_flags "${RC_SANITIZE_FLAGS}")
endif()
# The archive ODE's CMakeLists.txt writes: libode.a elsewhere; on Windows (MSVC and MinGW) its
# OUTPUT_NAME is ode_double/ode_single, and a static build adds the postfix s (Release) or sd
# (Debug): ode_doubles.lib, libode_doubles.a.
set(_rc_ode_name ode)
if(WIN32)
  set(_rc_ode_name ode_${RC_ODE_PRECISION})
  if(_rc_ode_build_type STREQUAL Debug)
    string(APPEND _rc_ode_name sd)
  else()
    string(APPEND _rc_ode_name s)
  endif()
endif()
set(_rc_ode_lib ${_rc_ode_prefix}/lib/${CMAKE_STATIC_LIBRARY_PREFIX}${_rc_ode_name}${CMAKE_STATIC_LIBRARY_SUFFIX})

# The ODE build gets the same target as ours: the toolchain file (cross builds: MinGW, zig),
# the architectures and SDK on Apple platforms, a cross target named on the command line, the
# MSVC runtime choice, and the user's compiler flags; not only the compilers.
set(_rc_ode_forward "")
if(CMAKE_TOOLCHAIN_FILE AND NOT IS_ABSOLUTE "${CMAKE_TOOLCHAIN_FILE}")
  # a relative path means the build tree's, else the source tree's: ODE's build is elsewhere
  if(EXISTS "${CMAKE_BINARY_DIR}/${CMAKE_TOOLCHAIN_FILE}")
    get_filename_component(CMAKE_TOOLCHAIN_FILE "${CMAKE_BINARY_DIR}/${CMAKE_TOOLCHAIN_FILE}" ABSOLUTE)
  else()
    get_filename_component(CMAKE_TOOLCHAIN_FILE "${CMAKE_SOURCE_DIR}/${CMAKE_TOOLCHAIN_FILE}" ABSOLUTE)
  endif()
endif()
foreach(var CMAKE_TOOLCHAIN_FILE CMAKE_OSX_ARCHITECTURES CMAKE_OSX_DEPLOYMENT_TARGET
    CMAKE_OSX_SYSROOT CMAKE_SYSROOT CMAKE_FIND_ROOT_PATH CMAKE_C_COMPILER_TARGET
    CMAKE_CXX_COMPILER_TARGET CMAKE_C_COMPILER_LAUNCHER CMAKE_CXX_COMPILER_LAUNCHER
    CMAKE_MSVC_RUNTIME_LIBRARY CMAKE_AR CMAKE_RANLIB
    ANDROID_ABI ANDROID_PLATFORM ANDROID_STL CMAKE_ANDROID_ARCH_ABI CMAKE_ANDROID_NDK)
  if(DEFINED ${var} AND NOT "${${var}}" STREQUAL "")
    # a list (two architectures) goes through as one argument: LIST_SEPARATOR below
    string(REPLACE ";" "|" _v "${${var}}")
    list(APPEND _rc_ode_forward "-D${var}=${_v}")
  endif()
endforeach()
if(DEFINED CMAKE_MSVC_RUNTIME_LIBRARY)
  list(APPEND _rc_ode_forward -DCMAKE_POLICY_DEFAULT_CMP0091=NEW)
endif()
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_TOOLCHAIN_FILE)
  # a cross build named on the command line (e.g. -DCMAKE_SYSTEM_NAME=iOS)
  foreach(var CMAKE_SYSTEM_NAME CMAKE_SYSTEM_PROCESSOR CMAKE_SYSTEM_VERSION)
    if(${var})
      list(APPEND _rc_ode_forward "-D${var}=${${var}}")
    endif()
  endforeach()
endif()
# A multi-config generator (Visual Studio, Xcode) builds and installs ODE in the configuration
# chosen above whatever configuration ours is built in, so the archive has the name expected.
set(_rc_ode_steps "")
if(CMAKE_CONFIGURATION_TYPES)
  set(_rc_ode_steps
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --config ${_rc_ode_build_type}
    INSTALL_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --config ${_rc_ode_build_type} --target install)
endif()
ExternalProject_Add(rc_ode_build
  SOURCE_DIR ${_rc_ode_src}
  BINARY_DIR ${_rc_ode_work}/build
  STAMP_DIR ${_rc_ode_work}/stamp
  INSTALL_DIR ${_rc_ode_prefix}
  CMAKE_ARGS
    -DCMAKE_INSTALL_PREFIX=<INSTALL_DIR>
    -DCMAKE_INSTALL_LIBDIR=lib
    -DCMAKE_BUILD_TYPE=${_rc_ode_build_type}
    "-DCMAKE_C_FLAGS=${CMAKE_C_FLAGS} ${_rc_ode_flags}"
    "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS} ${_rc_ode_flags}"
    "-DCMAKE_C_FLAGS_DEBUG=-O1 -g"
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g"
    -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_SHARED_LIBS=OFF
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON
    -DCMAKE_C_VISIBILITY_PRESET=hidden
    -DCMAKE_CXX_VISIBILITY_PRESET=hidden
    -DCMAKE_VISIBILITY_INLINES_HIDDEN=ON
    -DODE_WITH_DEMOS=OFF
    -DODE_WITH_TESTS=OFF
    -DODE_WITH_OPCODE=ON
    -DODE_WITH_GIMPACT=OFF
    -DODE_WITH_LIBCCD=OFF
    -DODE_WITH_OU=ON
    -DODE_NO_BUILTIN_THREADING_IMPL=ON
    -DODE_DOUBLE_PRECISION=${_rc_ode_double}
    ${_rc_ode_forward}
  LIST_SEPARATOR |
  ${_rc_ode_steps}
  BUILD_BYPRODUCTS ${_rc_ode_lib}
  UPDATE_COMMAND ""
  STEP_TARGETS install)
file(MAKE_DIRECTORY ${_rc_ode_prefix}/include)
add_library(rc_ode_static STATIC IMPORTED GLOBAL)
set_target_properties(rc_ode_static PROPERTIES IMPORTED_LOCATION ${_rc_ode_lib})
target_include_directories(rc_ode_static INTERFACE ${_rc_ode_prefix}/include)
add_dependencies(rc_ode_static rc_ode_build)
find_package(Threads REQUIRED)
add_library(rc_ode INTERFACE)
target_link_libraries(rc_ode INTERFACE rc_ode_static Threads::Threads)
target_compile_definitions(rc_ode INTERFACE ${RC_ODE_DEFINES})
