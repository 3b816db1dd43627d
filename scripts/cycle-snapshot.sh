#!/usr/bin/env bash
# Writes every cycle figure a refactoring must keep into OUT_DIR: DroNet's per-layer run on
# gap8-emu in both arithmetic modes (when the release data is there), and each guest
# program's (the kernel benchmarks among them) console, exit code and --stats JSON. Take
# one snapshot before a change and one after, then `diff -r BEFORE AFTER`.
# Usage: scripts/cycle-snapshot.sh BUILD_DIR OUT_DIR
set -uo pipefail
cd "$(dirname "$0")/.."
build=$1
out=$2
mkdir -p "$out/guest"
emu="$build/runtime/emu/gap8-emu"
at="$build/autotiler/cli/autotiler"
data=../shared/pulp-dronet-v1
if [[ -d "$data/weights" ]]; then
  for g in dronet dronet_int32; do
    "$at" run "graphs/$g.yaml" --weights "$data/weights" --input "$data/frame_22.pgm" \
      --target emu >"$out/$g.emu.txt" 2>&1
  done
else
  echo "cycle-snapshot: $data not found: DroNet runs skipped"
fi
: >"$out/guest/exit-codes.txt"
for elf in "$build"/gap8/tests/guest/*/*.elf; do
  n=$(basename "$elf" .elf)
  timeout 600 "$emu" -q --stats "$out/guest/$n.stats.json" "$elf" >"$out/guest/$n.out" 2>&1
  echo "$n $?" >>"$out/guest/exit-codes.txt"
done
echo "cycle-snapshot: $out"
