#!/usr/bin/env bash
# Installs what is missing, builds Relief and runs it: the viewer when a display is available, otherwise
# a headless render of the built-in default terrain and its height map, printing where they are.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
relief=build/release/app/relief
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "run: opening the viewer (close the window or press Esc to quit)"
  exec "$relief" view "$@"
fi
mkdir -p out
echo "run: no display; rendering the default terrain headless into out/"
"$relief" render --out out/terrain.png "$@"
"$relief" heightmap --out out/heightmap.png
"$relief" heightmap --out out/heightmap.tif
echo "run: wrote $(pwd)/out/terrain.png, out/heightmap.png (16-bit), out/heightmap.tif (float32) and their .json sidecars"
