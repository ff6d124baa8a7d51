#!/usr/bin/env bash
# Fresh Debian 12 machine to a first result: installs what is missing, builds,
# and runs the built-in default job (the fitted whip held by the planar arm).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

./scripts/install-deps.sh
./scripts/build.sh
"${WHIP_BUILD_DIR:-build}/whip" info --whip fitted --arm planar
