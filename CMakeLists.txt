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
option(WHIP_SANITIZE "Build everything with -fsanitize=address,undefined (scripts/test-sanitizers.sh)" OFF)
if(WHIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyxml2 REQUIRED)  # MJCF import (Debian libtinyxml2-dev)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)

# NLopt's C++ build (libnlopt_cxx): only it has AGS and StoGO. Debian ships
# two NLoptConfig.cmake; pick the C++ one.
find_package(NLopt CONFIG REQUIRED
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx /usr/local/lib/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ library (Debian libnlopt-cxx-dev) was not found")
endif()

# pagmo2 (Debian libpagmo-dev, with Boost and TBB): the batch-parallel PSO and
# ant colony of optimize/batch_search.hpp.
find_package(Pagmo CONFIG)
if(NOT TARGET Pagmo::pagmo)
  message(FATAL_ERROR "pagmo2 (Debian libpagmo-dev) was not found: scripts/install-deps.sh installs it")
endif()

include(cmake/WhipWarnings.cmake)
include(cmake/WhipMujoco.cmake)
include(cmake/WhipMpi.cmake)
include(cmake/EmbedJson.cmake)

# ---- the library: one target per layer, whip::whip for all of them -----------
include(cmake/WhipLayers.cmake)
file(GLOB WHIP_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp core/io/*.cpp)
file(GLOB WHIP_DYNAMICS_SOURCES CONFIGURE_DEPENDS dynamics/*.cpp)
file(GLOB WHIP_INTEGRATOR_SOURCES CONFIGURE_DEPENDS integrators/*.cpp)
file(GLOB WHIP_CONTROL_SOURCES CONFIGURE_DEPENDS control/*.cpp)
file(GLOB WHIP_OPTIMIZE_SOURCES CONFIGURE_DEPENDS optimize/*.cpp optimize/signal/*.cpp)
file(GLOB WHIP_STUDY_SOURCES CONFIGURE_DEPENDS apps/studies/*.cpp)

# The data files, embedded at build time (cmake/EmbedJson.cmake).
whip_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/data/presets ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.cpp
                core/presets.hpp EmbeddedPreset embedded_presets)
whip_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/data/thesis ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_thesis_data.cpp
                optimize/thesis_data.hpp EmbeddedThesisFile embedded_thesis_files)
whip_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/data/movements ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_movement_data.cpp
                optimize/movement.hpp EmbeddedMovementFile embedded_movement_files)

# The version and `git describe` (core/io/provenance.hpp), refreshed at every build.
set(WHIP_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
set(WHIP_DESCRIBE_ARGS -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${WHIP_BUILD_INFO} -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/WhipDescribe.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${WHIP_DESCRIBE_ARGS})
add_custom_target(whip_build_info COMMAND ${CMAKE_COMMAND} ${WHIP_DESCRIBE_ARGS} BYPRODUCTS ${WHIP_BUILD_INFO}
                  COMMENT "whip version and git describe" VERBATIM)

find_package(Threads REQUIRED)
set(WHIP_SUNDIALS SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
# json is public: core/io/provenance.hpp; threads: the thread pool of core/io/parallel.hpp.
whip_add_layer(core SOURCES ${WHIP_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.cpp
                            ${WHIP_BUILD_INFO}
               USES Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads PRIVATE_LIBS fmt::fmt tinyxml2::tinyxml2)
add_dependencies(whip_core whip_build_info)
whip_add_layer(dynamics SOURCES ${WHIP_DYNAMICS_SOURCES} USES whip_core PRIVATE_LIBS fmt::fmt)
whip_add_layer(integrators SOURCES ${WHIP_INTEGRATOR_SOURCES} USES whip_dynamics PRIVATE_LIBS fmt::fmt ${WHIP_SUNDIALS})
whip_add_layer(control SOURCES ${WHIP_CONTROL_SOURCES} USES whip_dynamics PRIVATE_LIBS fmt::fmt)
whip_add_layer(optimize SOURCES ${WHIP_OPTIMIZE_SOURCES}
                                ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_thesis_data.cpp
                                ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_movement_data.cpp
               USES whip_integrators whip_control PRIVATE_LIBS fmt::fmt NLopt::nlopt_cxx Pagmo::pagmo)
# whip::whip: the engine, every layer below the studies.
add_library(whip_lib INTERFACE)
add_library(whip::whip ALIAS whip_lib)
set_target_properties(whip_lib PROPERTIES EXPORT_NAME whip)
target_link_libraries(whip_lib INTERFACE whip_core whip_dynamics whip_integrators whip_control whip_optimize)

# ---- the studies: whip::studies (each thesis experiment as a library call) ----
whip_add_layer(studies SOURCES ${WHIP_STUDY_SOURCES} USES whip_lib PRIVATE_LIBS fmt::fmt)

# ---- the executable: whip ---------------------------------------------------
file(GLOB WHIP_APP_SOURCES CONFIGURE_DEPENDS apps/cli/*.cpp)
add_executable(whip ${WHIP_APP_SOURCES})
target_link_libraries(whip PRIVATE whip::studies CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
whip_layer_includes(whip cli FOLDERS ${WHIP_FOLDERS_studies} apps/mujoco apps/mpi apps/cli)
whip_set_warnings(whip)
if(WHIP_NATIVE)
  target_compile_options(whip PRIVATE -march=native)
endif()

# ---- the optional MuJoCo 2.2 bridge (crosscheck, MuJoCo columns of bench) ----
# It may use the studies, never apps/cli.
if(WHIP_HAVE_MUJOCO)
  file(GLOB WHIP_MUJOCO_SOURCES CONFIGURE_DEPENDS apps/mujoco/*.cpp)
  add_library(whip_mujoco STATIC ${WHIP_MUJOCO_SOURCES})
  target_link_libraries(whip_mujoco PUBLIC whip::studies mujoco::mujoco PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
  whip_layer_includes(whip_mujoco mujoco FOLDERS ${WHIP_FOLDERS_studies} apps/mujoco)
  target_compile_definitions(whip_mujoco PUBLIC WHIP_WITH_MUJOCO=1)
  whip_set_warnings(whip_mujoco)
  target_link_libraries(whip PRIVATE whip_mujoco)
endif()

# ---- the optional MPI engine of whip sweep (apps/mpi) --------------------------
if(WHIP_HAVE_MPI)
  add_library(whip_mpi STATIC apps/mpi/mpi_engine.cpp)
  target_link_libraries(whip_mpi PUBLIC whip::studies PRIVATE MPI::MPI_CXX fmt::fmt)
  whip_layer_includes(whip_mpi mpi FOLDERS ${WHIP_FOLDERS_studies} apps/mpi)
  target_compile_definitions(whip_mpi PUBLIC WHIP_WITH_MPI=1)
  whip_set_warnings(whip_mpi)
  target_link_libraries(whip PRIVATE whip_mpi)
endif()

# ---- the package: staged <whip/...> headers, install rules, whipConfig.cmake ----
include(cmake/WhipPackage.cmake)

# ---- the Python module `whip` (apps/python, pybind11) ------------------------
option(WHIP_BUILD_PYTHON "Build the Python module whip (Debian pybind11-dev python3-dev python3-numpy)" ON)
if(WHIP_BUILD_PYTHON)
  add_subdirectory(apps/python)
endif()

# ---- benchmarks and tests ---------------------------------------------------
# The general 6-D baseline the bench times the passes against and the tests check them against.
if(WHIP_BUILD_BENCH OR WHIP_BUILD_TESTS)
  add_library(whip_baseline STATIC apps/bench/baseline.cpp)
  target_link_libraries(whip_baseline PUBLIC whip::whip)
  whip_layer_includes(whip_baseline bench FOLDERS ${WHIP_FOLDERS_optimize} apps/bench)
  whip_set_warnings(whip_baseline)
  # The controlled step against the baseline, in one process (ctest step_speed_ratio, label bench).
  add_executable(whip_step_ratio apps/bench/step_ratio.cpp)
  target_link_libraries(whip_step_ratio PRIVATE whip::studies whip_baseline fmt::fmt nlohmann_json::nlohmann_json)
  whip_set_warnings(whip_step_ratio)
  whip_layer_includes(whip_step_ratio step_ratio FOLDERS ${WHIP_FOLDERS_studies} apps/bench)
endif()
if(WHIP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(whip_bench apps/bench/bench_dynamics.cpp)
    target_link_libraries(whip_bench PRIVATE whip::whip whip_baseline benchmark::benchmark)
  else()
    message(STATUS "Google Benchmark not found: whip_bench is not built")
  endif()
endif()

# The fuzz targets (tests/fuzz/fuzz_<name>.cpp), replayed by ctest and fuzzed by scripts/fuzz.sh.
set(WHIP_FUZZ_TARGETS model_json model_mjcf sweep_spec evaluations_csv trajectory_csv)
if(WHIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- the libFuzzer targets (clang only; scripts/fuzz.sh) ---------------------
# The five parsers of files a user hands over: model files (JSON, MJCF), sweep
# specs, an optimisation's evaluations.csv (the resume replay) and trajectory
# CSVs. Their library code is compiled once more, instrumented for libFuzzer,
# as one static library the targets link (only the objects they use). It may
# share a build folder with WHIP_SANITIZE (scripts/test-sanitizers.sh builds both).
option(WHIP_BUILD_FUZZER "Build the libFuzzer targets whip_fuzz_* (needs clang)" OFF)
if(WHIP_BUILD_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WHIP_BUILD_FUZZER needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_library(whip_fuzz_lib STATIC
    ${WHIP_CORE_SOURCES} ${WHIP_DYNAMICS_SOURCES} ${WHIP_INTEGRATOR_SOURCES} ${WHIP_CONTROL_SOURCES}
    ${WHIP_OPTIMIZE_SOURCES} ${WHIP_STUDY_SOURCES}
    ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_thesis_data.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_movement_data.cpp
    ${WHIP_BUILD_INFO})
  add_dependencies(whip_fuzz_lib whip_build_info)
  target_include_directories(whip_fuzz_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(whip_fuzz_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt tinyxml2::tinyxml2
                        NLopt::nlopt_cxx Pagmo::pagmo Threads::Threads SUNDIALS::cvode SUNDIALS::nvecserial
                        SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
  target_compile_options(whip_fuzz_lib PUBLIC -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  foreach(_target ${WHIP_FUZZ_TARGETS})
    add_executable(whip_fuzz_${_target} tests/fuzz/fuzz_${_target}.cpp)
    target_link_libraries(whip_fuzz_${_target} PRIVATE whip_fuzz_lib)
    target_link_options(whip_fuzz_${_target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
