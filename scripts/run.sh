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
"$relief" render --preset presets/rolling-hills.json --trees --camera-pos 200,262,200 --look-at 0,170,-200 \
  --out out/forest.png 2>/dev/null
"$relief" lsystem --grammar species/oak.lsys --out out/oak.obj >/dev/null
echo "run: wrote $(pwd)/out/terrain.png, out/heightmap.png (16-bit), out/heightmap.tif (float32) and their .json"
echo "     sidecars, out/forest.png (trees grown from the L-systems in species/) and out/oak.obj (+ .mtl)"
