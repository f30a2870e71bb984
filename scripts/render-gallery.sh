#!/usr/bin/env bash
# Renders every preset in presets/ with `relief render` into docs/images/gallery/ and writes
# docs/gallery.md from the presets' names and descriptions.
# Usage: scripts/render-gallery.sh [path/to/relief]   (default: build/release/app/relief)
set -euo pipefail
cd "$(dirname "$0")/.."
relief=${1:-build/release/app/relief}
out=docs/images/gallery
mkdir -p "$out"
page=docs/gallery.md
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
{
  echo "# Gallery"
  echo
  echo "Every preset shipped in \`presets/\`, rendered by \`relief render --preset presets/NAME.json\` at"
  echo "960x540 on llvmpipe. \`scripts/render-gallery.sh\` renders them again and rewrites this page."
  echo
} >"$tmp"
for preset in presets/*.json; do
  name=$(basename "$preset" .json)
  [ "$name" = default ] && continue
  "$relief" render --preset "$preset" --out "$out/$name.png" --width 960 --height 540 >/dev/null
  echo "gallery: $out/$name.png"
  # Name, description and layer count as Relief writes presets: one top-level key per line, one
  # "blend" key per layer.
  title=$(sed -n 's/^  "name": "\(.*\)",\{0,1\}$/\1/p' "$preset")
  description=$(sed -n 's/^  "description": "\(.*\)",\{0,1\}$/\1/p' "$preset")
  layers=$(grep -c '"blend"' "$preset" || true)
  {
    echo "## $title"
    echo
    echo "$description ($layers layer$([ "$layers" = 1 ] || echo s); \`presets/$name.json\`)"
    echo
    echo "![$title](images/gallery/$name.png)"
    echo
  } >>"$tmp"
done
mv "$tmp" "$page"
trap - EXIT
echo "gallery: $page"
