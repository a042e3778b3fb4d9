file(GLOB RC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.c)
foreach(src ${RC_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE react_c m)
  target_compile_options(${name} PRIVATE ${RC_WARNINGS})
endforeach()

# The soak (bench/soak.c): 20 characters pushed at random for minutes, every frame checked, memory
# sampled. It counts the heap by interposing malloc in its own binary (glibc, not under the
# sanitizers, which interpose malloc themselves); -rdynamic lets the library's calls reach it.
add_executable(bench_soak ${CMAKE_CURRENT_SOURCE_DIR}/soak.c)
target_link_libraries(bench_soak PRIVATE react_c m)
target_compile_options(bench_soak PRIVATE ${RC_WARNINGS})
target_compile_definitions(bench_soak PRIVATE RC_SOAK_CLIP="${PROJECT_SOURCE_DIR}/data/mocap/cmu/35_01.bvh")
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT RC_SANITIZE_FLAGS)
  target_compile_definitions(bench_soak PRIVATE RC_HEAP_COUNT)
  target_link_options(bench_soak PRIVATE -rdynamic)
endif()

# The crowd benchmark (bench/bench_crowd.c): its job system for enqueue_task/finish_task uses
# pthreads, and it counts heap allocations per step and bytes per character by interposing malloc
# in its own binary, as the soak does (glibc, not under the sanitizers).
find_package(Threads REQUIRED)
target_link_libraries(bench_crowd PRIVATE Threads::Threads)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT RC_SANITIZE_FLAGS)
  target_compile_definitions(bench_crowd PRIVATE RC_HEAP_COUNT)
  target_link_options(bench_crowd PRIVATE -rdynamic)
endif()
