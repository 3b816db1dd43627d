#!/usr/bin/env bash
# Regenerates the checked-in generated code (generated/<net>/) from graphs/<net>.yaml with the
# autotiler of a build tree, exactly as the golden test (Codegen.GoldenFilesOfDroNet in
# tests/autotiler/codegen_test.cc) regenerates it. Usage: scripts/update-golden.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target autotiler -j2 >/dev/null
at="$build/autotiler/cli/autotiler"
for net in dronet; do
  "$at" generate "graphs/$net.yaml" -o "generated/$net" --source-name "graphs/$net.yaml" >/dev/null
  echo "updated generated/$net/"
done
