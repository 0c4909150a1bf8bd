#!/usr/bin/env bash
# ctest's browser/viewer: records a small bench (one method on a mission of its own) and two
# episodes of the generated suite (two layouts), writes the self-contained viewer HTML of each
# and drives them in headless Chromium. Exit 77 (ctest SKIP_RETURN_CODE) only when chromium is not installed.
# usage: run_viewer_test.sh UAVNAV_CLI WORK_DIR   (env UAVNAV_BROWSER_MODULES: playwright-core)
set -euo pipefail
cli="$1"
work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
chromium="${UAVNAV_CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "SKIP: no chromium at $chromium (scripts/test installs Debian's chromium)"
  exit 77
fi
command -v node > /dev/null || { echo "browser test: node is not installed (scripts/test installs it)" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
"$cli" bench --config "$here/bench_small.yaml" --out "$work/bench" --record-episodes 2 --quiet --threads 1 > /dev/null
"$cli" view "$work/bench/recordings/bench.json" --out "$work/viewer.html"
# Seeds 1000009 and 1000010: the last episode of layout 100000 and the first of layout 100001.
"$cli" eval --controller straight --scenario "$here/../../configs/scenarios/generated_test.yaml" \
  --episodes 2 --seed 1000009 --quiet --threads 1 --record "$work/generated.json" > /dev/null
"$cli" view "$work/generated.json" --out "$work/generated.html"
node "$here/viewer_test.cjs" "$work/viewer.html" "$work/bench/recordings/bench.json" "$work/viewer_screenshot.png" "$cli" \
  "$work/generated.html" "$work/generated.json"
# A scenario with map files: voxel and mesh chunks drawn (docs/map_files.md).
"$cli" eval --controller straight --scenario "$here/../../configs/scenarios/map_files_example.yaml" \
  --episodes 1 --quiet --threads 1 --record "$work/maps.json" > /dev/null
"$cli" view "$work/maps.json" --out "$work/maps.html"
node "$here/map_viewer_test.cjs" "$work/maps.html" "$work/maps.json" "$work/maps_screenshot.png"
