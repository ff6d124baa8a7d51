find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB WHIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(whip_tests main.cpp ${WHIP_TEST_SOURCES})
target_link_libraries(whip_tests PRIVATE whip::studies Catch2::Catch2)
whip_set_warnings(whip_tests)
catch_discover_tests(whip_tests)

# Command-line behaviour of the spatial task (exit codes, one-line errors).
if(TARGET whip)
  # The golden-output record (issue 12): every documented example command gives
  # the same JSON, to every printed digit, except the timing keys.
  if(WHIP_HAVE_MUJOCO)
    set(WHIP_GOLDEN_MUJOCO 1)
  else()
    set(WHIP_GOLDEN_MUJOCO 0)
  endif()
  add_test(NAME golden_outputs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_golden.py $<TARGET_FILE:whip>
                   --mujoco ${WHIP_GOLDEN_MUJOCO})
  set_tests_properties(golden_outputs PROPERTIES TIMEOUT 600)
  add_test(NAME cli_spatial_task COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_spatial_task.sh $<TARGET_FILE:whip>)
endif()

# The MuJoCo cross-check (label `mujoco`), when the bridge is built.
if(WHIP_HAVE_MUJOCO)
  file(GLOB WHIP_MUJOCO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/test_*.cpp)
  add_executable(whip_mujoco_tests main.cpp ${WHIP_MUJOCO_TEST_SOURCES})
  target_link_libraries(whip_mujoco_tests PRIVATE whip_mujoco Catch2::Catch2)
  whip_set_warnings(whip_mujoco_tests)
  catch_discover_tests(whip_mujoco_tests PROPERTIES LABELS mujoco)
  add_test(NAME cli_crosscheck_task
           COMMAND whip crosscheck --task planar --whip short --duration 1 --states 10 --repeats 1 --timing-steps 200 --json)
  set_tests_properties(cli_crosscheck_task PROPERTIES LABELS mujoco
                       PASS_REGULAR_EXPRESSION "\"qacc_max_rel_err\":[0-9.e-]+.*\"speedup\":[0-9.e+-]+")
else()
  # Without the bridge `whip crosscheck` says so on one line and exits 2.
  add_test(NAME cli_crosscheck_not_built
           COMMAND sh -c "\"$0\" crosscheck --task planar 2>&1 | grep -q 'MuJoCo support is not built' && { \"$0\" crosscheck --task planar 2>/dev/null; test $? -eq 2; }"
                   $<TARGET_FILE:whip>)
endif()
