#!/usr/bin/env bash
# Sets up, builds and runs every test: the main configuration (host + GAP8 guest, emulator
# tests included), the AddressSanitizer/UndefinedBehaviorSanitizer configuration of the host
# code, and a short bounded run of each fuzz target.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each stage's heading carries the seconds since the start: the log shows where CI time goes.
stage() { echo "== [$SECONDS s] $*"; }
AT_WITH_BROWSER=1 scripts/setup.sh  # chromium: the report's screenshot test
# Chromium was installed just above, so the screenshot test must run, not skip.
export AT_REQUIRE_BROWSER=1

stage "build (release, host + GAP8 guest)"
scripts/build.sh build
stage "tests (release)"
ctest --test-dir build --output-on-failure -j "$(nproc)"

stage "build (ASan + UBSan, host code)"
# -O1 -g1 (line tables for the reports): 2.5x faster to build than -O2 -g.
scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAT_SANITIZE=ON -DAT_GUEST=OFF \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
stage "tests (ASan + UBSan)"
ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -LE slow

stage "fuzz (bounded)"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DAT_FUZZ=ON -DAT_GUEST=OFF >/dev/null
# Only the fuzz targets (and what they link): the rest is covered by the builds above.
mapfile -t fuzzers < <(ninja -C build-fuzz -t targets all | grep -o '^fuzz_[A-Za-z0-9_]*' | sort -u)
if ((${#fuzzers[@]})); then cmake --build build-fuzz -j "$(nproc)" --target "${fuzzers[@]}"; fi
# 15 s a target: a smoke run on every CI build (scripts/fuzz.sh DIR SECONDS runs longer ones).
scripts/fuzz.sh build-fuzz "${AT_FUZZ_SECONDS:-15}"
stage "done"
