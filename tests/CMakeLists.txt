# CTest suites. Each test is a small C program that links the shared library and asserts
# measurable behaviour (tests/test_util.h has the assertion helpers).
set(RC_SHARED_DIR "${PROJECT_SOURCE_DIR}/data" CACHE PATH "where mocap/cmu/ (the motion clips the tests use) lives")

function(rc_add_test name)
  # pose_math.c is compiled in as well: the library hides it, and tests use it to measure angles.
  add_executable(${name} ${name}.c ${PROJECT_SOURCE_DIR}/src/math/pose_math.c
    ${PROJECT_SOURCE_DIR}/src/reaction/step_planning.c)
  target_link_libraries(${name} PRIVATE react_c m Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src ${CGLM_INCLUDE_DIR})
  target_compile_options(${name} PRIVATE ${RC_WARNINGS})
  target_compile_definitions(${name} PRIVATE RC_SHARED_DIR="${RC_SHARED_DIR}" RC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB RC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${RC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  rc_add_test(${name})
endforeach()
# the scenario suite runs cases through the shared scenario runner
target_link_libraries(test_scenarios PRIVATE rc_scenarios)
target_link_libraries(test_wild PRIVATE rc_scenarios)
target_link_libraries(test_terrain PRIVATE rc_scenarios)

# Internal tests: linked with the library's objects and ODE themselves (they call ODE and hidden
# functions directly).
foreach(name test_ode_handlers test_leg_ik test_ground_at test_idle test_virtual_force test_fk_cache
    test_heap_steady)
  add_executable(${name} internal/${name}.c $<TARGET_OBJECTS:react_c_obj>)
  target_link_libraries(${name} PRIVATE rc_ode m Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/tests
    ${PROJECT_SOURCE_DIR}/src ${CGLM_INCLUDE_DIR})
  # (RC_BUILDING_LIBRARY: the library's functions are in the program itself, not imported from
  # a DLL)
  target_compile_definitions(${name} PRIVATE ${RC_ODE_DEFINES} RC_BUILDING_LIBRARY)
  target_compile_options(${name} PRIVATE ${RC_WARNINGS} ${RC_SANITIZE_FLAGS})
  target_link_options(${name} PRIVATE ${RC_SANITIZE_FLAGS})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endforeach()
target_compile_definitions(test_idle PRIVATE RC_SHARED_DIR="${RC_SHARED_DIR}")
# test_heap_steady counts the heap by defining malloc itself (bench/heap_count.h, as the soak and
# the crowd benchmark do; glibc, and not under the sanitizers, which define it too)
target_include_directories(test_heap_steady PRIVATE ${PROJECT_SOURCE_DIR}/bench)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT RC_SANITIZE_FLAGS)
  target_compile_definitions(test_heap_steady PRIVATE RC_HEAP_COUNT)
endif()

# The symbol check: only rc_* is exported and ODE is linked in, not loaded (a Windows DLL: and
# it needs no runtime DLL but Windows' own). A static archive exports nothing; MSVC builds have
# no objdump (not checked there).
if(NOT RC_STATIC AND NOT MSVC)
  add_test(NAME exported_symbols
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:react_c> -DOBJDUMP=${CMAKE_OBJDUMP}
      -P ${PROJECT_SOURCE_DIR}/cmake/check_symbols.cmake)
endif()
# A release build for an older glibc (cmake/toolchains/zig-*.cmake sets RC_GLIBC_BASELINE):
# the library asks for no newer symbol version and no libstdc++/libgcc_s.
if(RC_GLIBC_BASELINE AND NOT RC_STATIC)
  add_test(NAME glibc_baseline
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:react_c> -DBASELINE=${RC_GLIBC_BASELINE}
      -P ${PROJECT_SOURCE_DIR}/cmake/check_glibc.cmake)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/motion/CMakeLists.txt)
  add_subdirectory(motion)
endif()
