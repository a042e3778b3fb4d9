add_executable(rc_demo demo.c)
target_link_libraries(rc_demo PRIVATE react_c m)
target_compile_options(rc_demo PRIVATE ${RC_WARNINGS})
