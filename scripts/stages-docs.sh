#!/usr/bin/env bash
# Rewrites the stage parameter tables of docs/manual.md (between <!-- stages:begin --> and
# <!-- stages:end -->) from `relief stages --markdown`: the stages' own parameter descriptions.
# Usage: scripts/stages-docs.sh [path/to/relief]   (default: build/ci/app/relief)
set -euo pipefail
cd "$(dirname "$0")/.."
relief=${1:-build/ci/app/relief}
tables=$(mktemp)
trap 'rm -f "$tables"' EXIT
"$relief" stages --markdown >"$tables"
python3 - "$tables" <<'PY'
import sys
tables = open(sys.argv[1]).read().strip()
path = "docs/manual.md"
text = open(path).read()
begin, end = "<!-- stages:begin -->", "<!-- stages:end -->"
a, b = text.index(begin), text.index(end)
open(path, "w").write(text[: a + len(begin)] + "\n" + tables + "\n" + text[b:])
PY
echo "stages-docs: docs/manual.md tables from $relief stages --markdown"
