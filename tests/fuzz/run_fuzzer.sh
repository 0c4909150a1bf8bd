#!/usr/bin/env bash
# ctest label fuzz: runs one libFuzzer target for a bounded time.
# Usage: run_fuzzer.sh <fuzzer> <work dir> <default seconds> <seed folder>...
# UAVNAV_FUZZ_SECONDS overrides the time (seconds). New inputs go to <work dir>/corpus (kept
# between runs, never into the source tree); a crash, hang (> 10 s for one input), leak or
# sanitizer report fails the test and leaves the input in <work dir>/artifacts/.
set -euo pipefail
fuzzer="$1" work="$2" seconds="${UAVNAV_FUZZ_SECONDS:-$3}"
shift 3
mkdir -p "$work/corpus" "$work/artifacts"
seeds=()
for dir in "$@"; do
  [ -d "$dir" ] && seeds+=("$dir")
done
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" "${seeds[@]}"
