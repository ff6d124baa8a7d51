# The installable package (issue 20).
#
# Build tree: build/include/whip/<layer> links to each layer's folder, so that
# `#include <whip/dynamics/aba.hpp>` works for in-project code (apps/python,
# through the whip_staged_headers target) as it does for an installed package;
# build/share/whip/plots links to apps/plots, where build/whip finds its plot
# scripts.
#
# Install (cmake --install build --prefix P):
#   P/lib/libwhip_{core,dynamics,integrators,control,optimize,studies}.a   (position-independent
#   code; whip::whip links the five engine layers, whip::studies the studies)
#   P/include/whip/{core,dynamics,integrators,control,optimize,studies}/*.hpp
#   P/lib/cmake/whip/whipConfig.cmake, whipConfigVersion.cmake, whipTargets.cmake
#   P/bin/whip, P/share/whip/plots/*.py, P/share/whip/data/...
#   P/share/doc/whip/docs/, examples/ (the C++ example with its
#   CMakeLists.txt, notebooks/*.ipynb)
# Until the project's own includes use the <whip/...> form, the installed
# targets also put P/include/whip on the include path (headers include each
# other as "core/model.hpp"), and P/include/whip/apps/studies links to studies.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(WHIP_LAYERS core dynamics integrators control optimize)
set(WHIP_STAGED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include/whip)
file(MAKE_DIRECTORY ${WHIP_STAGED_INCLUDE} ${CMAKE_CURRENT_BINARY_DIR}/share/whip)
foreach(_layer IN LISTS WHIP_LAYERS)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${_layer} ${WHIP_STAGED_INCLUDE}/${_layer} SYMBOLIC)
endforeach()
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/apps/studies ${WHIP_STAGED_INCLUDE}/studies SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/apps/plots ${CMAKE_CURRENT_BINARY_DIR}/share/whip/plots SYMBOLIC)
# In-project code written in the installed form links this (apps/python does).
add_library(whip_staged_headers INTERFACE)
target_include_directories(whip_staged_headers INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include)

set(WHIP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/whip)
install(TARGETS whip_core whip_dynamics whip_integrators whip_control whip_optimize whip_lib whip_studies
        EXPORT whipTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS whip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(_layer IN LISTS WHIP_LAYERS)
  install(DIRECTORY ${_layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whip/${_layer} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY apps/studies/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whip/studies FILES_MATCHING PATTERN "*.hpp")
install(CODE "
  set(_apps \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/whip/apps\")
  file(MAKE_DIRECTORY \"\${_apps}\")
  file(CREATE_LINK ../studies \"\${_apps}/studies\" SYMBOLIC)")
install(DIRECTORY apps/plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/whip/plots FILES_MATCHING PATTERN "*.py" PATTERN "viewer.html" PATTERN "viewer.js")
install(DIRECTORY data/presets data/thesis data/movements DESTINATION ${CMAKE_INSTALL_DATADIR}/whip/data)
# whip(1), made by help2man from whip's own --help each time whip is linked (scripts/make-man.sh),
# and the bash completion, which reads the installed whip's --help: `man whip`, `whip <TAB>`.
find_program(WHIP_HELP2MAN help2man)
if(NOT WHIP_HELP2MAN)
  message(FATAL_ERROR "help2man not found: the man page needs Debian help2man (run scripts/install-deps.sh)")
endif()
add_custom_command(TARGET whip POST_BUILD
                   COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make-man.sh $<TARGET_FILE:whip>
                           ${CMAKE_CURRENT_BINARY_DIR}/share/man/man1/whip.1
                   COMMENT "whip.1 (help2man)" VERBATIM)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/share/man/man1/whip.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES apps/cli/completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME whip)
# The licence (BSD-3-Clause), the README, the changelog and the citation: share/doc/whip.
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The docs and the examples (the C++ program with its CMakeLists.txt, the notebook): share/doc/whip.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES examples/CMakeLists.txt examples/whip_example.cpp DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(DIRECTORY examples/notebooks DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples FILES_MATCHING PATTERN "*.ipynb")

install(EXPORT whipTargets NAMESPACE whip:: DESTINATION ${WHIP_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/whipConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/whipConfig.cmake
                              INSTALL_DESTINATION ${WHIP_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/whipConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/whipConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/whipConfigVersion.cmake
        DESTINATION ${WHIP_INSTALL_CMAKEDIR})
