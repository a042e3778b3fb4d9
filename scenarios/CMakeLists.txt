# Scenario definitions and measures shared by the evaluation tool, tests, samples and benches.
add_library(rc_scenarios STATIC scenario.c)
target_include_directories(rc_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rc_scenarios PUBLIC react_c m)
target_compile_options(rc_scenarios PRIVATE ${RC_WARNINGS})
