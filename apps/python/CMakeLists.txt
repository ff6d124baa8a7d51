# The Python module `whip` (pybind11, Debian pybind11-dev python3-dev; numpy at
# run time, pytest for its tests). A missing piece fails the configure: the
# Python tests never disappear silently (-DWHIP_BUILD_PYTHON=OFF leaves them out
# on purpose). The module lands in build/python (PYTHONPATH=build/python) and
# `cmake --install` puts it in P/${WHIP_PYTHON_INSTALL_DIR}.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with python3-numpy (not a pyenv shim on PATH)
endif()
find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(FATAL_ERROR "The Python module needs Python's headers (Debian python3-dev); or pass -DWHIP_BUILD_PYTHON=OFF")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 (Debian pybind11-dev); or pass -DWHIP_BUILD_PYTHON=OFF")
endif()
foreach(_module numpy pytest)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import ${_module}" RESULT_VARIABLE _missing OUTPUT_QUIET ERROR_QUIET)
  if(_missing)
    message(FATAL_ERROR "${Python_EXECUTABLE} cannot import ${_module} (Debian python3-${_module}), which the Python "
                        "module and its tests need; or pass -DWHIP_BUILD_PYTHON=OFF")
  endif()
endforeach()
# For tests/CMakeLists.txt (FindPython's results are local to this folder).
set(WHIP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The interpreter the Python module is built for")
message(STATUS "Python module whip: ${Python_EXECUTABLE} ${Python_VERSION}, pybind11 ${pybind11_VERSION}")

file(GLOB WHIP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(whip_python ${WHIP_PYTHON_SOURCES})
set_target_properties(whip_python PROPERTIES OUTPUT_NAME whip LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(whip_python PRIVATE whip::studies whip_staged_headers fmt::fmt)
whip_set_warnings(whip_python)

set(WHIP_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS whip_python LIBRARY DESTINATION ${WHIP_PYTHON_INSTALL_DIR})
