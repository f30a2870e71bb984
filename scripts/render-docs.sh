#!/usr/bin/env bash
# Renders the pictures of docs/ with `relief render`, so the manual shows what this build produces.
# Usage: scripts/render-docs.sh [path/to/relief]   (default: build/release/app/relief)
set -euo pipefail
cd "$(dirname "$0")/.."
relief=${1:-build/release/app/relief}
out=docs/images
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# render NAME 'JSON preset fragment' [extra relief render options]: missing keys keep their defaults.
render() {
  local name=$1 preset=$2
  shift 2
  echo "$preset" >"$work/$name.json"
  "$relief" render --preset "$work/$name.json" --out "$out/$name.png" --width 400 --height 225 "$@" >/dev/null
  echo "docs: $out/$name.png"
}

"$relief" render --out "$out/default.png" --width 960 --height 540 >/dev/null && echo "docs: $out/default.png"
for preset in presets/*.json; do
  name=$(basename "$preset" .json)
  "$relief" render --preset "$preset" --out "$out/preset-$name.png" --width 400 --height 225 >/dev/null
  echo "docs: $out/preset-$name.png"
done

for basis in perlin value simplex worley; do render "basis-$basis" "{\"fbm\": {\"noise\": \"$basis\"}}"; done
render "basis-worley-f2-f1" '{"fbm": {"noise": "worley", "cellular": {"return": "f2-f1"}}}'
render "fractal-fbm" '{"fbm": {"fractal": "fbm"}}'
render "fractal-turbulence" '{"fbm": {"fractal": "turbulence", "offset": -150}}'
for fractal in ridged hybrid hetero; do
  render "fractal-$fractal" "{\"fbm\": {\"fractal\": \"$fractal\", \"amplitude\": 250, \"offset\": -150}}"
done
render "fractal-warp" '{"fbm": {"fractal": "warp"}}'
render "fractal-derivative" '{"fbm": {"fractal": "derivative", "amplitude": 600}}'
render "fractal-none" '{"fbm": {"fractal": "none", "amplitude": 600}}'
render "shape-terrace" '{"layers": [{"noise": {"amplitude": 500}, "shape": {"terrace_step": 60, "terrace_sharpness": 0.6}}]}'
render "shape-power" '{"layers": [{"noise": {"amplitude": 500, "offset": 0}, "shape": {"power": 2, "offset": 50}}]}'
render "shape-abs-invert" '{"layers": [{"noise": {"amplitude": 500}, "shape": {"absolute": true, "invert": true, "offset": 400}}]}'
render "blend-mask" '{"layers": [{"noise": {"amplitude": 150, "gain": 0.45}},
  {"noise": {"fractal": "ridged", "amplitude": 700, "offset": -100, "seed": 3}, "blend": "mask",
   "mask": {"noise": {"fractal": "none", "amplitude": 1.2, "offset": 0.3, "frequency": 0.0004, "seed": 9}}}]}'
render "period-2x2" '{"fbm": {"period": 2, "frequency": 0.00048828125},
  "window": {"origin_x": -4096, "origin_z": -4096, "extent": 8192}}' --pitch 89 --distance 0.75 --yaw 0
for octaves in 1 3 8; do render "octaves-$octaves" "{\"fbm\": {\"octaves\": $octaves}}"; done
for gain in 0.35 0.5 0.65; do render "gain-$gain" "{\"fbm\": {\"gain\": $gain}}"; done
for lacunarity in 1.6 2.0 2.8; do render "lacunarity-$lacunarity" "{\"fbm\": {\"lacunarity\": $lacunarity}}"; done
for frequency in 0.0005 0.0009765625 0.002; do render "frequency-$frequency" "{\"fbm\": {\"frequency\": $frequency}}"; done
for amplitude in 200 450 800; do render "amplitude-$amplitude" "{\"fbm\": {\"amplitude\": $amplitude}}"; done
for offset in -150 0 150; do render "offset-$offset" "{\"fbm\": {\"offset\": $offset}}"; done
for seed in 0 1 2; do render "seed-$seed" "{\"fbm\": {\"seed\": $seed}}"; done
for azimuth in 45 135 270; do render "sun-azimuth-$azimuth" "{\"shading\": {\"sun_azimuth_deg\": $azimuth}}"; done
for elevation in 8 30 70; do render "sun-elevation-$elevation" "{\"shading\": {\"sun_elevation_deg\": $elevation}}"; done
for sea in -100 0 100; do render "sea-level-$sea" "{\"shading\": {\"sea_level\": $sea}}"; done
for snow in 200 400 1000; do render "snow-height-$snow" "{\"shading\": {\"snow_height\": $snow}}"; done
for slope in 30 48 80; do render "rock-slope-$slope" "{\"shading\": {\"rock_slope_deg\": $slope}}"; done
for scale in 0.5 1 2; do render "height-scale-$scale" "{\"shading\": {\"height_scale\": $scale}}"; done
for fog in 0 0.35 1.5; do render "fog-$fog" "{\"shading\": {\"fog_density\": $fog}}"; done
# Light and sky (docs/manual.md "Light, shadows and sky"): each effect off and on under a low sun.
low_sun='"sun_elevation_deg": 12, "sun_azimuth_deg": 250'
render "light-all-off" "{\"shading\": {$low_sun, \"shadows\": false, \"ambient_occlusion\": false, \"atmosphere\": false}}"
render "light-shadows" "{\"shading\": {$low_sun, \"ambient_occlusion\": false, \"atmosphere\": false}}"
render "light-ambient-occlusion" "{\"shading\": {$low_sun, \"shadows\": false, \"atmosphere\": false}}"
render "light-all-on" "{\"shading\": {$low_sun}}"
# Ground materials: the colour bands against the materials, over the window, near the endless terrain's
# ground, and on an eroded terrain whose hydraulic stage left rivers.
render "materials-off" '{"shading": {"materials": false}}' --distance 0.45 --pitch 28
render "materials-on" '{}' --distance 0.45 --pitch 28
render "materials-near-off" '{"shading": {"materials": false}}' --infinite --camera-pos 1500,135,-700 --look-at 1000,60,-1200
render "materials-near-on" '{}' --infinite --camera-pos 1500,135,-700 --look-at 1000,60,-1200
sed 's/"materials": true/"materials": false/' presets/default-rivers.json >"$work/rivers-bands.json"
for look in bands materials; do
  preset=presets/default-rivers.json
  [[ $look == bands ]] && preset=$work/rivers-bands.json
  "$relief" render --preset "$preset" --out "$out/materials-rivers-$look.png" --width 400 --height 225 --distance 0.5 \
    --pitch 35 >/dev/null 2>&1 && echo "docs: $out/materials-rivers-$look.png"
done
for ev in -1 0 1; do render "exposure-$ev" "{\"shading\": {\"exposure_ev\": $ev}}"; done
for elevation in 2 10 45; do render "atmosphere-sun-$elevation" "{\"shading\": {\"sun_elevation_deg\": $elevation}}" --pitch 8 --distance 0.6; done
render "lod-grid" '{}' --samples 1
render "lod-tess" '{"lod": {"mode": "tess"}}' --samples 1
render "lod-levels" '{"lod": {"mode": "tess"}}' --samples 1 --show-levels
render "lod-wireframe" '{"lod": {"mode": "tess", "target_edge_px": 12}}' --samples 1 --wireframe
"$relief" render --infinite --camera-pos 0,650,0 --look-at 600,450,-1000 --out "$out/endless-origin.png" --width 400 --height 225 >/dev/null && echo "docs: $out/endless-origin.png"
"$relief" render --infinite --camera-pos 1000000,900,1000000 --look-at 1000500,600,999000 --out "$out/endless-far.png" --width 400 --height 225 >/dev/null && echo "docs: $out/endless-far.png"
"$relief" render --infinite --camera-pos 1000000,900,1000000 --look-at 1000500,600,999000 --wireframe --samples 1 --out "$out/endless-wireframe.png" --width 400 --height 225 >/dev/null && echo "docs: $out/endless-wireframe.png"
"$relief" render --planet --out "$out/planet-orbit.png" --width 400 --height 225 >/dev/null && echo "docs: $out/planet-orbit.png"
"$relief" render --planet --geo 40,65,1500 --yaw 70 --pitch 12 --out "$out/planet-hills.png" --width 400 --height 225 >/dev/null && echo "docs: $out/planet-hills.png"
"$relief" render --planet --geo 40,65,2 --yaw 70 --pitch 2 --out "$out/planet-ground.png" --width 400 --height 225 >/dev/null && echo "docs: $out/planet-ground.png"
for species in balsam-fir scots-pine oak hazel dead-tree; do
  "$relief" lsystem --grammar species/$species.lsys --render "$out/species-$species.png" --width 240 --height 320 >/dev/null &&
    echo "docs: $out/species-$species.png"
done
"$relief" render --preset presets/rolling-hills.json --trees --camera-pos 200,262,200 --look-at 0,170,-200 \
  --tree-density 2 --out "$out/trees.png" --width 640 --height 360 >/dev/null 2>&1 && echo "docs: $out/trees.png"
"$relief" render --scene materials --out "$out/materials.png" --width 640 --height 360 >/dev/null && echo "docs: $out/materials.png"
"$relief" heightmap --planet --size 256 --out "$out/planet-equirectangular.png" --noise simplex --frequency 0.00000025 \
  --amplitude 3000 --octaves 6 >/dev/null && rm -f "$out/planet-equirectangular.png.json" && echo "docs: $out/planet-equirectangular.png"
render "window-far" '{"window": {"origin_x": 100000, "origin_z": -50000, "extent": 4096}}'
render "window-wide" '{"window": {"origin_x": -8192, "origin_z": -8192, "extent": 16384}}'

# Erosion (docs/manual.md "Erosion"): the default terrain at 513², as generated and through the stages.
# Erosion: the alpine preset as generated and eroded (presets/alpine-eroded.json).
cp presets/alpine.json "$work/erosion-before.json"
cp presets/alpine-eroded.json "$work/erosion-after.json"
for name in erosion-before erosion-after; do
  "$relief" render --preset "$work/$name.json" --out "$out/$name.png" --width 640 --height 360 --quiet >/dev/null
  echo "docs: $out/$name.png"
done

# Before and after (docs/manual.md "Light, shadows and sky"): this build's half. The before half was
# rendered by commit fa37bad with the same commands and is kept as it is.
ba=$out/before-after
sed -e 's/"sun_azimuth_deg": [0-9.]*/"sun_azimuth_deg": 250.0/' -e 's/"sun_elevation_deg": [0-9.]*/"sun_elevation_deg": 14.0/' \
  presets/alpine.json >"$work/alpine-low-sun.json"
"$relief" render --out "$ba/after-default.png" --width 480 --height 270 >/dev/null
"$relief" render --preset "$work/alpine-low-sun.json" --out "$ba/after-alpine-low-sun.png" --width 480 --height 270 >/dev/null
"$relief" render --infinite --camera-pos 0,650,0 --look-at 600,450,-1000 --out "$ba/after-endless.png" --width 480 --height 270 >/dev/null
"$relief" render --planet --out "$ba/after-planet-orbit.png" --width 480 --height 270 >/dev/null
"$relief" render --planet --geo 40,65,1500 --yaw 70 --pitch 12 --out "$ba/after-planet-hills.png" --width 480 --height 270 >/dev/null
echo "docs: $ba/after-*.png"
