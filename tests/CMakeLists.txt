find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB WHIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(whip_tests main.cpp ${WHIP_TEST_SOURCES})
target_link_libraries(whip_tests PRIVATE whip::whip Catch2::Catch2)
whip_set_warnings(whip_tests)
catch_discover_tests(whip_tests)

# Command-line behaviour of the spatial task (exit codes, one-line errors).
if(TARGET whip)
  add_test(NAME cli_spatial_task COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_spatial_task.sh $<TARGET_FILE:whip>)
endif()
