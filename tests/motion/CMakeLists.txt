# Motion layer tests: BVH reading/writing, sampling, contacts, retargeting, recording.
foreach(name test_motion_bvh test_motion_sampling test_motion_contacts test_motion_retarget test_motion_record
             test_motion_character)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.c)
    rc_add_test(${name})
    target_compile_definitions(${name} PRIVATE RC_MOTION_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endforeach()
