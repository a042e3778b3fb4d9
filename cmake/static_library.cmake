# RC_STATIC=ON: react_c is a static archive (libreact_c.a; react_c.lib with MSVC) holding the
# library's objects (react_c_obj, compiled once) and all of ODE's, so a program links this one
# archive, plus what ODE needs from the platform: the C++ runtime (ODE is C++), libm and threads.
# Those are the archive's interface (CMake target react_c::react_c, pkg-config's Libs), so a C
# program links with the C compiler: cc app.c $(pkg-config --cflags --libs react_c).
add_library(react_c STATIC $<TARGET_OBJECTS:react_c_obj>)
add_dependencies(react_c rc_ode_build)
# No __declspec(dllimport/dllexport) on Windows: the functions are linked, not imported
# (include/react_c.h); the users of the target get the definition too.
target_compile_definitions(react_c_obj PRIVATE RC_STATIC_LIBRARY)
target_compile_definitions(react_c INTERFACE RC_STATIC_LIBRARY)
set(RC_PC_CFLAGS_EXTRA " -DRC_STATIC_LIBRARY")
get_target_property(_rc_ode_archive rc_ode_static IMPORTED_LOCATION)

if(APPLE)
  set(RC_STATIC_CXX_RUNTIME c++ CACHE STRING "C++ runtime library a program linking libreact_c.a needs")
elseif(MSVC)
  set(RC_STATIC_CXX_RUNTIME "" CACHE STRING "C++ runtime library a program linking react_c.lib needs")
elseif(RC_TOOLCHAIN_ZIG)
  set(RC_STATIC_CXX_RUNTIME c++ CACHE STRING "C++ runtime library a program linking libreact_c.a needs")
else()
  set(RC_STATIC_CXX_RUNTIME stdc++ CACHE STRING "C++ runtime library a program linking libreact_c.a needs")
endif()
set(_rc_static_libs ${RC_STATIC_CXX_RUNTIME})
if(NOT MSVC)
  list(APPEND _rc_static_libs m)
endif()
target_link_libraries(react_c INTERFACE ${_rc_static_libs} Threads::Threads)
# the same for pkg-config (Libs:)
set(RC_STATIC_LINK_FLAGS_TEXT "")
foreach(l ${_rc_static_libs})
  string(APPEND RC_STATIC_LINK_FLAGS_TEXT " -l${l}")
endforeach()
if(CMAKE_THREAD_LIBS_INIT)
  string(APPEND RC_STATIC_LINK_FLAGS_TEXT " ${CMAKE_THREAD_LIBS_INIT}")
elseif(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT ANDROID)
  # glibc 2.34 and newer have threads in libc; older ones, where the archive may be linked, do not
  string(APPEND RC_STATIC_LINK_FLAGS_TEXT " -lpthread")
endif()
string(STRIP "${RC_STATIC_LINK_FLAGS_TEXT}" RC_STATIC_LINK_FLAGS_TEXT)
# the installed package config looks Threads up for the interface
set(RC_CONFIG_DEPENDENCIES "include(CMakeFindDependencyMacro)\nfind_dependency(Threads)")

# ODE's objects go into the archive after it is written. A new ODE archive rewrites ours.
set_property(TARGET react_c APPEND PROPERTY LINK_DEPENDS ${_rc_ode_archive})
if(MSVC)
  # lib.exe takes other libraries as inputs and copies their members in
  set_property(TARGET react_c APPEND PROPERTY STATIC_LIBRARY_OPTIONS ${_rc_ode_archive})
elseif(APPLE)
  find_program(RC_LIBTOOL libtool)
  if(NOT RC_LIBTOOL)
    message(FATAL_ERROR "libtool (Xcode's) not found: it merges ODE into libreact_c.a")
  endif()
  add_custom_command(TARGET react_c POST_BUILD
    COMMAND ${RC_LIBTOOL} -static -no_warning_for_no_symbols -o $<TARGET_FILE:react_c>.merged
      $<TARGET_FILE:react_c> ${_rc_ode_archive}
    COMMAND ${CMAKE_COMMAND} -E rename $<TARGET_FILE:react_c>.merged $<TARGET_FILE:react_c>
    COMMENT "Adding ODE's objects to libreact_c.a")
else()
  # GNU ar, llvm-ar (zig ar) and MinGW's ar: an MRI script (member names may repeat)
  add_custom_command(TARGET react_c POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DAR=${CMAKE_AR} -DARCHIVE=$<TARGET_FILE:react_c>
      -DADD=${_rc_ode_archive} -P ${PROJECT_SOURCE_DIR}/cmake/merge_archives.cmake
    COMMENT "Adding ODE's objects to libreact_c.a")
endif()
