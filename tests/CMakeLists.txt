find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB WHIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(whip_tests main.cpp ${WHIP_TEST_SOURCES})
target_link_libraries(whip_tests PRIVATE whip::whip Catch2::Catch2)
whip_set_warnings(whip_tests)
catch_discover_tests(whip_tests)
