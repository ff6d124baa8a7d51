#!/usr/bin/env bash
# Installs what is missing, builds everything (reusing what run-default.sh
# built), and runs the whole test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

./scripts/install-deps.sh
./scripts/build.sh
ctest --test-dir "${WHIP_BUILD_DIR:-build}" --output-on-failure -j"${WHIP_JOBS:-$(nproc)}"
