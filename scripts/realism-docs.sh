#!/usr/bin/env bash
# Rewrites the realism table of docs/manual.md (between <!-- realism:begin --> and <!-- realism:end -->)
# from `relief analyze --json`: every eroded shipped preset (presets/*-eroded.json) before and after its
# stages, at the preset's own size, next to the real DEM of tests/data. The date, commit and command are
# written with the table, so its figures are never typed by hand.
# Usage: scripts/realism-docs.sh [path/to/relief]   (default: build/ci/app/relief)
set -euo pipefail
cd "$(dirname "$0")/.."
relief=${1:-build/ci/app/relief}
channel_area=2e4
rows=$(mktemp -d)
trap 'rm -rf "$rows"' EXIT
"$relief" analyze tests/data/jacksboro-dem.pfm --spacing 74.48,92.46 --channel-area "$channel_area" --json \
  >"$rows/0 Jacksboro DEM (real)"
for eroded in presets/*-eroded.json; do
  place=$(basename "$eroded" -eroded.json)
  "$relief" analyze --preset "presets/$place.json" --channel-area "$channel_area" --json >"$rows/1 $place"
  "$relief" analyze --preset "$eroded" --channel-area "$channel_area" --json --quiet >"$rows/2 $place-eroded"
done
python3 - "$rows" "$channel_area" "$(git rev-parse --short HEAD)" <<'PY'
import json, os, sys, datetime
files = sorted(os.listdir(sys.argv[1]), key=lambda f: (f[0] != "0", f[2:].replace("-eroded", ""), f))
rows = [(f[2:], open(os.path.join(sys.argv[1], f)).read()) for f in files]
out = [f"Measured {datetime.date.today().isoformat()} at commit {sys.argv[3]} by `scripts/realism-docs.sh` "
       f"(`relief analyze --channel-area {sys.argv[2]}`; presets at their own 1024² size, 4 m spacing; the "
       "eroded ones run their stages on the CPU reference).", "",
       "| map | θ | r² of θ | h | hypsometric integral | β | closed depressions | channel cells |",
       "|---|---|---|---|---|---|---|---|"]
for name, text in rows:
    j = json.loads(text)
    label = f"**{name}**" if name.endswith("-eroded") else name
    out.append(f"| {label} | {j['concavity']:.3f} | {j['slope_area_fit']['r_squared']:.2f} | "
               f"{j['hack_exponent']:.3f} | {j['hypsometric_integral']:.3f} | {j['spectral_slope']:.2f} | "
               f"{100 * j['depression_fraction']:.2f} % | {j['channel_cells']} |")
path = "docs/manual.md"
text = open(path).read()
begin, end = "<!-- realism:begin -->", "<!-- realism:end -->"
a, b = text.index(begin), text.index(end)
open(path, "w").write(text[: a + len(begin)] + "\n" + "\n".join(out) + "\n" + text[b:])
PY
echo "realism-docs: docs/manual.md realism table from $relief analyze"
