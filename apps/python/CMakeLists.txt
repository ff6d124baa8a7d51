# The Python package `whip` (pybind11, Debian pybind11-dev python3-dev; numpy at
# run time, pytest for its tests): whip/__init__.py and the extension
# whip/_whip.*.so. A missing piece fails the configure: the Python tests never
# disappear silently (-DWHIP_BUILD_PYTHON=OFF leaves them out on purpose). The
# package lands in build/python/whip (PYTHONPATH=build/python) and
# `cmake --install` puts it in P/${WHIP_PYTHON_INSTALL_DIR}/whip.
#
# `pip install .` (pyproject.toml, apps/python/pip_backend.py) configures with
# the tests and benchmarks off, builds whip_python (and whip), and installs the
# component `pip` (excluded from a plain `cmake --install`) into the wheel:
# whip/ and, with WHIP_PIP_CLI, the CLI in whip/cli/bin with its plot scripts
# in whip/cli/share/whip/plots, run by the console command `whip` (whip/_cli.py).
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
set(_modules numpy)
if(WHIP_BUILD_TESTS)
  list(APPEND _modules pytest)
endif()
foreach(_module IN LISTS _modules)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import ${_module}" RESULT_VARIABLE _missing OUTPUT_QUIET ERROR_QUIET)
  if(_missing)
    message(FATAL_ERROR "${Python_EXECUTABLE} cannot import ${_module} (Debian python3-${_module}), which the Python "
                        "module and its tests need; or pass -DWHIP_BUILD_PYTHON=OFF")
  endif()
endforeach()
# For tests/CMakeLists.txt (FindPython's results are local to this folder).
set(WHIP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The interpreter the Python module is built for")
message(STATUS "Python module whip: ${Python_EXECUTABLE} ${Python_VERSION}, pybind11 ${pybind11_VERSION}")

set(WHIP_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/whip)
file(GLOB WHIP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(whip_python ${WHIP_PYTHON_SOURCES})
set_target_properties(whip_python PROPERTIES OUTPUT_NAME _whip LIBRARY_OUTPUT_DIRECTORY ${WHIP_PYTHON_PACKAGE})
target_link_libraries(whip_python PRIVATE whip::studies fmt::fmt)
whip_layer_includes(whip_python python FOLDERS ${WHIP_FOLDERS_studies} apps/python)
whip_set_warnings(whip_python)
# The package's Python files, copied beside the extension (a configure re-runs when one changes).
file(GLOB WHIP_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/whip/*.py)
foreach(_file IN LISTS WHIP_PYTHON_FILES)
  get_filename_component(_name ${_file} NAME)
  configure_file(${_file} ${WHIP_PYTHON_PACKAGE}/${_name} COPYONLY)
endforeach()
file(GLOB _old_module ${PROJECT_BINARY_DIR}/python/whip.*.so)  # the single-module layout before the package
if(_old_module)
  file(REMOVE ${_old_module})
endif()

set(WHIP_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS whip_python LIBRARY DESTINATION ${WHIP_PYTHON_INSTALL_DIR}/whip)
install(FILES ${WHIP_PYTHON_FILES} DESTINATION ${WHIP_PYTHON_INSTALL_DIR}/whip)

# The wheel's tree (component pip, relative to the wheel's root).
option(WHIP_PIP_CLI "pip install: put the whip CLI in the wheel, as the console command whip" ON)
install(TARGETS whip_python LIBRARY DESTINATION whip COMPONENT pip EXCLUDE_FROM_ALL)
install(FILES ${WHIP_PYTHON_FILES} DESTINATION whip COMPONENT pip EXCLUDE_FROM_ALL)
if(WHIP_PIP_CLI)
  install(TARGETS whip RUNTIME DESTINATION whip/cli/bin COMPONENT pip EXCLUDE_FROM_ALL)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/plots/ DESTINATION whip/cli/share/whip/plots COMPONENT pip
          EXCLUDE_FROM_ALL FILES_MATCHING PATTERN "*.py" PATTERN "viewer.html" PATTERN "viewer.js")
endif()
