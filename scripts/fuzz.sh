#!/usr/bin/env bash
# Runs every fuzz target of a fuzz build for a bounded time each, on its seed corpus.
# Usage: scripts/fuzz.sh BUILD_DIR SECONDS
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$1
secs=$2
shopt -s nullglob
ran=0
for f in "$dir"/tests/fuzz/fuzz_*; do
  [[ -x "$f" && ! -d "$f" ]] || continue
  name=$(basename "$f")
  corpus=$(mktemp -d)
  seeds=tests/fuzz/seeds/${name#fuzz_}
  [[ -d "$seeds" ]] && cp -r "$seeds"/. "$corpus"/
  echo "fuzz: $name for ${secs}s"
  "$f" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=0 \
    "$corpus" >"$dir/$name.log" 2>&1 || { tail -n 40 "$dir/$name.log"; exit 1; }
  rm -rf "$corpus"
  ran=$((ran + 1))
done
echo "fuzz: $ran targets ran without a crash, leak or hang"
