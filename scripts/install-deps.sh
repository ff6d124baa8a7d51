#!/usr/bin/env bash
# Installs the Debian 12 packages whip needs to build, test and plot, and only
# those that are missing (nothing is run when all are present). Uses sudo when
# not root and sudo exists. The optional packages (MuJoCo 2.2 for the
# cross-check; libqhull-dev, whose include folder Debian's mujocoConfig.cmake
# names; the OpenGL headers its find_dependency(OpenGL) needs) are installed
# when the distribution has them, skipped otherwise.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev catch2 libbenchmark-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libsundials-dev libnlopt-cxx-dev
  python3-matplotlib
)
optional=(libmujoco-dev libqhull-dev libgl-dev libopengl-dev)

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }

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
  echo "install-deps: optional ${missing_optional[*]} missing, no root or sudo to install them: building without MuJoCo"
  exit 0
else
  echo "install-deps: missing ${missing[*]}, and neither root nor sudo is available to install them" >&2
  exit 1
fi

"${as_root[@]}" apt-get update
for pkg in "${missing_optional[@]}"; do  # only what this distribution has a candidate for
  if apt-cache policy "$pkg" 2>/dev/null | grep -q 'Candidate: [0-9]'; then
    missing+=("$pkg")
  else
    echo "install-deps: optional $pkg is not available here: whip builds without the MuJoCo cross-check"
  fi
done
[ "${#missing[@]}" -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
