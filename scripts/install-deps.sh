#!/usr/bin/env bash
# Installs the Debian 12 packages whip needs to build, test and plot, and only
# those that are missing (nothing is run when all are present). Uses sudo when
# not root and sudo exists.
#
# Required: the toolchain (with ccache, the compiler cache of scripts/build.sh), the libraries of the engine and the CLI, the MuJoCo
# 2.2 cross-check (libmujoco-dev, plus libqhull-dev, whose include folder
# Debian's mujocoConfig.cmake names, and the OpenGL headers its
# find_dependency(OpenGL) needs), OpenMPI for the sweeps, pybind11/numpy/pytest
# for the Python module, Pillow for the animations, clang with libFuzzer's
# runtime (libclang-rt-14-dev is only a Recommends of clang, so it is named),
# three.js (libjs-three, inlined into `whip animate --out FILE.html`) and headless
# chromium for the viewer's ctest, help2man for the man page.
# Optional: ffmpeg (MP4 animations), installed when the distribution has it.
#
# The apt output goes to a log file (WHIP_APT_LOG, default
# ${TMPDIR:-/tmp}/whip-install-deps.log), named on failure; this script prints
# one line saying what it installs.
set -euo pipefail

packages=(
  build-essential cmake git ccache
  libeigen3-dev catch2 libbenchmark-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libsundials-dev libnlopt-cxx-dev libpagmo-dev libtinyxml2-dev
  libmujoco-dev libqhull-dev libgl-dev libopengl-dev
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-dev python3-numpy python3-pytest python3-venv python3-nbconvert python3-ipykernel
  python3-matplotlib python3-pil
  clang libclang-rt-14-dev
  libjs-three chromium help2man
)
optional=(ffmpeg)

# True when the package is installed. The output is read into a variable first:
# piping a command into a quiet grep under pipefail fails at random when grep exits before the command has
# finished writing (SIGPIPE, status 141).
installed() {
  local status
  status=$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null) || return 1
  [[ "$status" == *"install ok installed"* ]]
}

# True when apt has an installation candidate for the package.
available() {
  local policy
  policy=$(apt-cache policy "$1" 2>/dev/null) || return 1
  [[ "$policy" =~ Candidate:\ [0-9] ]]
}

missing=()
for pkg in "${packages[@]}"; do
  installed "$pkg" || missing+=("$pkg")
done
missing_optional=()
for pkg in "${optional[@]}"; do
  installed "$pkg" || missing_optional+=("$pkg")
done

if [ "${#missing[@]}" -eq 0 ] && [ "${#missing_optional[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages and ${#optional[@]} optional ones are installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
elif [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: optional ${missing_optional[*]} missing, and no root or sudo to install it"
  exit 0
else
  echo "install-deps: missing ${missing[*]}, and neither root nor sudo is available to install them" >&2
  exit 1
fi

log="${WHIP_APT_LOG:-${TMPDIR:-/tmp}/whip-install-deps.log}"
: > "$log"
fail() {
  echo "install-deps: $1 failed; the apt log is $log (last lines below)" >&2
  tail -n 20 "$log" >&2
  exit 1
}

"${as_root[@]}" apt-get update >>"$log" 2>&1 || fail "apt-get update"
for pkg in "${missing_optional[@]}"; do
  if available "$pkg"; then
    missing+=("$pkg")
  else
    echo "install-deps: optional $pkg is not available here: MP4 animations are skipped (GIFs still work)"
  fi
done
for pkg in "${missing[@]}"; do
  [[ " ${optional[*]} " == *" $pkg "* ]] && continue
  available "$pkg" || fail "finding a candidate for the required package $pkg (is this Debian 12?)"
done
[ "${#missing[@]}" -eq 0 ] && exit 0

echo "install-deps: installing ${#missing[@]} packages and their dependencies (${missing[*]}); log in $log"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" \
  >>"$log" 2>&1 || fail "apt-get install"
echo "install-deps: done"
