# Sourced by scripts/build.sh and scripts/test-sanitizers.sh: when ccache is
# installed (scripts/install-deps.sh installs it) and WHIP_CCACHE is not 0,
# sets the array `compiler_cache` to the CMake argument that compiles through
# it. The cache lives outside the clone (ccache's own default, ~/.cache/ccache,
# or CCACHE_DIR), and CCACHE_BASEDIR is the clone's root, so that every clone
# on a machine, CI's fresh one included, shares its entries.
compiler_cache=()
if [ "${WHIP_CCACHE:-1}" != 0 ] && command -v ccache > /dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  # The sanitizer tree has line tables (-g...), for which ccache would also hash the build folder's absolute path
  # and so miss in every new clone; the line tables then name the first clone's folder, a cosmetic difference.
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
  compiler_cache=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
