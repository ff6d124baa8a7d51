# The optional MuJoCo 2.2 bridge. WHIP_WITH_MUJOCO: AUTO (default: use MuJoCo
# when found), ON (required) or OFF. Sets WHIP_HAVE_MUJOCO.
set(WHIP_WITH_MUJOCO AUTO CACHE STRING "Build the MuJoCo 2.2 bridge: AUTO, ON or OFF")
set_property(CACHE WHIP_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)
set(WHIP_HAVE_MUJOCO OFF)

if(WHIP_WITH_MUJOCO STREQUAL "AUTO")
  find_package(mujoco 2.2...<2.3 CONFIG QUIET)
elseif(WHIP_WITH_MUJOCO)
  find_package(mujoco 2.2...<2.3 CONFIG REQUIRED)
endif()

if(mujoco_FOUND AND TARGET mujoco::mujoco)
  # Debian's mujocoConfig.cmake names /usr/include/libqhull_r/, which only
  # libqhull-dev provides; CMake rejects an imported target with a missing
  # include folder. The bridge needs no qhull header, so drop what is missing.
  get_target_property(_whip_mj_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_whip_mj_kept)
  foreach(_dir IN LISTS _whip_mj_includes)
    if(EXISTS "${_dir}")
      list(APPEND _whip_mj_kept "${_dir}")
    else()
      message(WARNING "MuJoCo's CMake package names the missing folder ${_dir} (Debian: install libqhull-dev); ignoring it")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_whip_mj_kept}")
  set(WHIP_HAVE_MUJOCO ON)
  message(STATUS "MuJoCo ${mujoco_VERSION} found: building the cross-check bridge (apps/mujoco)")
else()
  message(STATUS "MuJoCo 2.2 NOT FOUND (WHIP_WITH_MUJOCO=${WHIP_WITH_MUJOCO}): building without the MuJoCo cross-check "
                 "(whip crosscheck and the 'mujoco' tests are left out; install libmujoco-dev libqhull-dev libgl-dev "
                 "libopengl-dev, or pass -DWHIP_WITH_MUJOCO=ON to make it required)")
endif()
