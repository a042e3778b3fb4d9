# libFuzzer targets for react_c: a project of its own (not part of the top-level build), so that
# it can fuzz any react_c tree -- this one, or an older checkout for a before/after comparison:
#
#   cmake -S fuzz -B build-fuzz -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14
#   cmake -S fuzz -B /tmp/fuzz-old ... -DRC_FUZZ_TREE=/path/to/old/checkout
#
# Everything is compiled with clang: the library's sources (from RC_FUZZ_TREE/src) with
# -fsanitize=fuzzer-no-link,address,undefined (coverage + sanitizers), ODE (from the ODE 0.16
# source cache, with that tree's cmake/patch_ode.cmake applied when it has one) in Debug at -O1
# with ASan + UBSan, so ODE's internal assertions are on and its memory errors are caught (ODE is
# not coverage-instrumented: the fuzzers steer by the library's edges, not the solver's). The
# fuzz targets link with -fsanitize=fuzzer. UBSan does not recover: any report is a crash.
# scripts/fuzz.sh drives it (README.md in this folder).
cmake_minimum_required(VERSION 3.16)
project(react_c_fuzz C CXX)

if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
endif()
get_filename_component(_rc_here_tree ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(RC_FUZZ_TREE ${_rc_here_tree} CACHE PATH "the react_c tree whose src/ and include/ are fuzzed")
set(RC_FUZZ_DATA_DIR ${_rc_here_tree}/data CACHE PATH "where mocap/cmu/*.bvh lives (the API fuzzer's clip)")
set(RC_ODE_SOURCE_DIR "" CACHE PATH "ODE 0.16.x source tree (default: $RC_DEPS_DIR/ode-0.16* or <tree>/.deps/ode-0.16*)")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE) # -O3; the sanitizer flags add line tables
endif()
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# -gline-tables-only: file:line in every stack, at a fraction of -g's compile and link time
set(RC_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -gline-tables-only)

# ODE ----------------------------------------------------------------------------------------
if(NOT RC_ODE_SOURCE_DIR)
  set(_cands "")
  if(DEFINED ENV{RC_DEPS_DIR})
    file(GLOB _cands LIST_DIRECTORIES true $ENV{RC_DEPS_DIR}/ode-0.16*)
  endif()
  file(GLOB _more LIST_DIRECTORIES true ${RC_FUZZ_TREE}/.deps/ode-0.16* ${_rc_here_tree}/.deps/ode-0.16*)
  list(APPEND _cands ${_more})
  list(LENGTH _cands _n)
  if(_n EQUAL 0)
    message(FATAL_ERROR "ODE 0.16.x source not found: run scripts/setup.sh, set RC_DEPS_DIR or RC_ODE_SOURCE_DIR")
  endif()
  list(GET _cands 0 _dir)
  set(RC_ODE_SOURCE_DIR ${_dir} CACHE PATH "ODE 0.16.x source tree" FORCE)
endif()
get_filename_component(RC_ODE_VERSION ${RC_ODE_SOURCE_DIR} NAME)
string(REPLACE "ode-" "" RC_ODE_VERSION ${RC_ODE_VERSION})
set(_ode_src ${PROJECT_BINARY_DIR}/ode-src)
if(EXISTS ${RC_FUZZ_TREE}/cmake/patch_ode.cmake)
  include(${RC_FUZZ_TREE}/cmake/patch_ode.cmake)
  rc_patch_ode(${RC_ODE_SOURCE_DIR} ${_ode_src})
  set(RC_FUZZ_ODE_PATCHED "patched by the tree's cmake/patch_ode.cmake")
elseif(NOT EXISTS ${_ode_src}/CMakeLists.txt)
  file(COPY "${RC_ODE_SOURCE_DIR}/" DESTINATION "${_ode_src}")
  set(RC_FUZZ_ODE_PATCHED "unpatched (the tree has no cmake/patch_ode.cmake)")
endif()
message(STATUS "react_c fuzz: tree ${RC_FUZZ_TREE}, ODE ${RC_ODE_VERSION} ${RC_FUZZ_ODE_PATCHED}")

include(ExternalProject)
string(REPLACE ";" " " _ode_flags "${RC_FUZZ_SAN}")
set(_ode_prefix ${PROJECT_BINARY_DIR}/ode)
set(_ode_lib ${_ode_prefix}/lib/libode.a)
ExternalProject_Add(rc_fuzz_ode_build
  SOURCE_DIR ${_ode_src}
  BINARY_DIR ${PROJECT_BINARY_DIR}/ode-build
  INSTALL_DIR ${_ode_prefix}
  CMAKE_ARGS
    -DCMAKE_INSTALL_PREFIX=<INSTALL_DIR>
    -DCMAKE_INSTALL_LIBDIR=lib
    -DCMAKE_BUILD_TYPE=Debug
    "-DCMAKE_C_FLAGS=${_ode_flags}"
    "-DCMAKE_CXX_FLAGS=${_ode_flags}"
    "-DCMAKE_C_FLAGS_DEBUG=-O1"
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1"
    -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_SHARED_LIBS=OFF
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON
    -DODE_WITH_DEMOS=OFF
    -DODE_WITH_TESTS=OFF
    -DODE_WITH_OPCODE=OFF
    -DODE_WITH_GIMPACT=OFF
    -DODE_WITH_LIBCCD=OFF
    -DODE_WITH_OU=ON
    -DODE_NO_BUILTIN_THREADING_IMPL=ON
    -DODE_DOUBLE_PRECISION=ON
  BUILD_BYPRODUCTS ${_ode_lib}
  UPDATE_COMMAND "")
file(MAKE_DIRECTORY ${_ode_prefix}/include)
add_library(rc_fuzz_ode STATIC IMPORTED)
set_target_properties(rc_fuzz_ode PROPERTIES IMPORTED_LOCATION ${_ode_lib})
target_include_directories(rc_fuzz_ode INTERFACE ${_ode_prefix}/include)
add_dependencies(rc_fuzz_ode rc_fuzz_ode_build)
find_package(Threads REQUIRED)

# The library, coverage-instrumented ------------------------------------------------------------
find_path(CGLM_INCLUDE_DIR cglm/cglm.h REQUIRED)
file(GLOB_RECURSE _rc_sources ${RC_FUZZ_TREE}/src/*.c)
add_library(rc_fuzz_lib STATIC ${_rc_sources})
target_include_directories(rc_fuzz_lib PUBLIC ${RC_FUZZ_TREE}/include PRIVATE ${RC_FUZZ_TREE}/src ${CGLM_INCLUDE_DIR})
target_compile_definitions(rc_fuzz_lib PRIVATE RC_BUILDING_LIBRARY dDOUBLE
  RC_ODE_VERSION_TEXT="${RC_ODE_VERSION}" RC_ODE_PRECISION_TEXT="double" RC_BUILD_TYPE_TEXT="fuzz")
target_compile_options(rc_fuzz_lib PRIVATE ${RC_FUZZ_SAN} -fsanitize=fuzzer-no-link)
target_link_libraries(rc_fuzz_lib PUBLIC rc_fuzz_ode Threads::Threads m)
add_dependencies(rc_fuzz_lib rc_fuzz_ode_build)

# The targets ---------------------------------------------------------------------------------
foreach(name fuzz_bvh fuzz_api)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.c)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE RC_FUZZ_DATA_DIR="${RC_FUZZ_DATA_DIR}")
  target_compile_options(${name} PRIVATE ${RC_FUZZ_SAN} -fsanitize=fuzzer -Wall -Wextra -Wno-unused-parameter)
  target_link_options(${name} PRIVATE ${RC_FUZZ_SAN} -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE rc_fuzz_lib)
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
endforeach()
