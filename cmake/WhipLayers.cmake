# The layers as build rules (issue 32, docs/architecture.md).
#
# Each layer is its own library target, linked only to the layers it may use:
#   core <- dynamics <- {integrators, control} <- optimize <- studies <- {mujoco, mpi, cli, python}
# and each target sees only the headers of those layers: its include folder,
# build/layers/<name>/, holds one link per allowed folder (core -> <source>/core,
# apps/studies -> <source>/apps/studies, ...). A file of dynamics/ that includes
# "optimize/whip_task.hpp" therefore fails to compile (ctest layer_violation).
#
#   whip_layer_includes(<target> <name> FOLDERS <folder>...)
#     gives <target> the include folder build/layers/<name> with those folders.

function(whip_layer_includes target name)
  cmake_parse_arguments(ARG "" "" "FOLDERS" ${ARGN})
  set(_root ${PROJECT_BINARY_DIR}/layers/${name})
  foreach(_folder IN LISTS ARG_FOLDERS)
    get_filename_component(_parent ${_root}/${_folder} DIRECTORY)
    file(MAKE_DIRECTORY ${_parent})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_folder} ${_root}/${_folder} SYMBOLIC)
  endforeach()
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "EXECUTABLE" OR _type STREQUAL "MODULE_LIBRARY")
    target_include_directories(${target} PRIVATE ${_root})
  else()
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${_root}>
                                                $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/whip>)
  endif()
endfunction()

# The folders each layer may include (itself last), as tests/layout/check_layout.py draws them.
set(WHIP_FOLDERS_core core)
set(WHIP_FOLDERS_dynamics ${WHIP_FOLDERS_core} dynamics)
set(WHIP_FOLDERS_integrators ${WHIP_FOLDERS_dynamics} integrators)
set(WHIP_FOLDERS_control ${WHIP_FOLDERS_dynamics} control)
set(WHIP_FOLDERS_optimize ${WHIP_FOLDERS_dynamics} integrators control optimize)
set(WHIP_FOLDERS_studies ${WHIP_FOLDERS_optimize} apps/studies)

#   whip_add_layer(<name> SOURCES <file>... USES <target>... [PRIVATE_LIBS <lib>...])
#     the static library whip_<name> (whip::<name> once installed), position-independent.
function(whip_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;USES;PRIVATE_LIBS" ${ARGN})
  add_library(whip_${name} STATIC ${ARG_SOURCES})
  add_library(whip::${name} ALIAS whip_${name})
  whip_layer_includes(whip_${name} ${name} FOLDERS ${WHIP_FOLDERS_${name}})
  target_link_libraries(whip_${name} PUBLIC ${ARG_USES} PRIVATE ${ARG_PRIVATE_LIBS})
  set_target_properties(whip_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  whip_set_warnings(whip_${name})
  if(WHIP_NATIVE)
    # Never passed on to consumers. Eigen's fixed-size types keep one layout on
    # both sides of the library's interface: alignment capped at 16 bytes.
    target_compile_options(whip_${name} PRIVATE -march=native)
    target_compile_definitions(whip_${name} PUBLIC EIGEN_MAX_ALIGN_BYTES=16)
  endif()
endfunction()
