add_executable(rc_eval rc_eval.c)
target_link_libraries(rc_eval PRIVATE rc_scenarios)
target_compile_options(rc_eval PRIVATE ${RC_WARNINGS})
target_compile_definitions(rc_eval PRIVATE RC_SHARED_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
