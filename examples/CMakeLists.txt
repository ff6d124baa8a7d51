# A program using the installed whip package:
#   cmake --install build --prefix P
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=P && cmake --build build-example
#   build-example/whip_example
cmake_minimum_required(VERSION 3.25)
project(whip_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(whip CONFIG REQUIRED)
add_executable(whip_example whip_example.cpp)
target_link_libraries(whip_example PRIVATE whip::whip)
