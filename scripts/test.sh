#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors and runs the whole test suite (unit and GL
# tests; GL tests run on Mesa llvmpipe through headless EGL, the viewer test under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@"
