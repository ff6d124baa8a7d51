cmake_minimum_required(VERSION 3.25)
project(whip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WHIP_BUILD_TESTS "Build the Catch2 tests" ON)
option(WHIP_BUILD_BENCH "Build the Google Benchmark binary" ON)
option(WHIP_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)

# NLopt's C++ build (libnlopt_cxx): only it has AGS and StoGO. Debian ships
# two NLoptConfig.cmake; pick the C++ one.
find_package(NLopt CONFIG REQUIRED
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx /usr/local/lib/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ library (Debian libnlopt-cxx-dev) was not found")
endif()

include(cmake/WhipWarnings.cmake)
include(cmake/WhipMujoco.cmake)
include(cmake/EmbedJson.cmake)

# ---- the library: whip::whip ------------------------------------------------
file(GLOB WHIP_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
file(GLOB WHIP_DYNAMICS_SOURCES CONFIGURE_DEPENDS dynamics/*.cpp)
file(GLOB WHIP_INTEGRATOR_SOURCES CONFIGURE_DEPENDS integrators/*.cpp)
file(GLOB WHIP_CONTROL_SOURCES CONFIGURE_DEPENDS control/*.cpp)
file(GLOB WHIP_OPTIMIZE_SOURCES CONFIGURE_DEPENDS optimize/*.cpp)

whip_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/data/presets ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.cpp
                core/presets.hpp EmbeddedPreset embedded_presets)
whip_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/data/thesis ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_thesis_data.cpp
                optimize/thesis_data.hpp EmbeddedThesisFile embedded_thesis_files)

add_library(whip_lib
  ${WHIP_CORE_SOURCES} ${WHIP_DYNAMICS_SOURCES} ${WHIP_INTEGRATOR_SOURCES}
  ${WHIP_CONTROL_SOURCES} ${WHIP_OPTIMIZE_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_thesis_data.cpp)
add_library(whip::whip ALIAS whip_lib)
set_target_properties(whip_lib PROPERTIES OUTPUT_NAME whip)
target_include_directories(whip_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(whip_lib PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
target_link_libraries(whip_lib PRIVATE NLopt::nlopt_cxx)
find_package(Threads REQUIRED)
target_link_libraries(whip_lib PUBLIC Threads::Threads)  # the landscape grid and compare-optimizers thread pools
target_link_libraries(whip_lib PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
whip_set_warnings(whip_lib)
if(WHIP_NATIVE)
  target_compile_options(whip_lib PUBLIC -march=native)
endif()

# ---- the studies: whip::studies (each thesis experiment as a library call) ----
file(GLOB WHIP_STUDY_SOURCES CONFIGURE_DEPENDS apps/studies/*.cpp)
add_library(whip_studies STATIC ${WHIP_STUDY_SOURCES})
add_library(whip::studies ALIAS whip_studies)
target_link_libraries(whip_studies PUBLIC whip::whip PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
whip_set_warnings(whip_studies)

# ---- the executable: whip ---------------------------------------------------
file(GLOB WHIP_APP_SOURCES CONFIGURE_DEPENDS apps/cli/*.cpp)
add_executable(whip ${WHIP_APP_SOURCES})
target_link_libraries(whip PRIVATE whip::studies CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
whip_set_warnings(whip)
target_compile_definitions(whip PRIVATE WHIP_VERSION="${PROJECT_VERSION}"
  WHIP_PLOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/apps/plots")  # --plot runs these scripts

# ---- the optional MuJoCo 2.2 bridge (crosscheck, MuJoCo columns of bench) ----
# It may use the studies, never apps/cli.
if(WHIP_HAVE_MUJOCO)
  file(GLOB WHIP_MUJOCO_SOURCES CONFIGURE_DEPENDS apps/mujoco/*.cpp)
  add_library(whip_mujoco STATIC ${WHIP_MUJOCO_SOURCES})
  target_link_libraries(whip_mujoco PUBLIC whip::studies mujoco::mujoco PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_definitions(whip_mujoco PUBLIC WHIP_WITH_MUJOCO=1)
  whip_set_warnings(whip_mujoco)
  target_link_libraries(whip PRIVATE whip_mujoco)
endif()

# ---- benchmarks and tests ---------------------------------------------------
if(WHIP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(whip_bench apps/bench/bench_dynamics.cpp)
    target_link_libraries(whip_bench PRIVATE whip::whip benchmark::benchmark)
  else()
    message(STATUS "Google Benchmark not found: whip_bench is not built")
  endif()
endif()

if(WHIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
