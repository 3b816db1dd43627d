#!/usr/bin/env bash
# The installed package as another project sees it: `cmake --install` into a temporary
# prefix, a CMake project of its own (tests/cli/consumer) built with find_package against it
# and run, the same program built with pkg-config, the installed commands' --version, and
# `autotiler run` from the moved prefix on the installed runtime, kernels and flow files.
# Usage: install_test.sh CMAKE BUILD_DIR C_COMPILER VERSION
set -euo pipefail
cmake=$1 build=$2 cc=$3 version=$4
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/at-install-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

"$cmake" --install "$build" --prefix "$prefix" >/dev/null
for f in bin/autotiler bin/gap8-emu include/rt/rt.h include/rt/rt_host.h include/bk/bk.h \
         lib/librt_host.a lib/libbk_host.a lib/cmake/GAP8AutoTiler/GAP8AutoTilerConfig.cmake \
         lib/pkgconfig/gap8-autotiler.pc; do
  [[ -e $prefix/$f ]] || { echo "FAIL: $f not installed"; exit 1; }
done
[[ $("$prefix/bin/autotiler" --version) == "autotiler $version" ]] || { echo "FAIL: autotiler --version"; exit 1; }
[[ $("$prefix/bin/gap8-emu" --version) == "gap8-emu $version" ]] || { echo "FAIL: gap8-emu --version"; exit 1; }

# find_package(GAP8AutoTiler): the generated network and a program of the consumer's own.
"$cmake" -S "$here/consumer" -B "$tmp/consumer" -DCMAKE_C_COMPILER="$cc" \
  -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; exit 1; }
"$cmake" --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
[[ -x $tmp/consumer/tiny ]] || { echo "FAIL: the generated network did not build"; exit 1; }
out=$("$tmp/consumer/relu")
[[ $out == "0 0 0 0 1 2 3 4" ]] || { echo "FAIL: relu printed '$out'"; exit 1; }

# pkg-config gap8-autotiler: the same program with the flags the .pc file gives.
flags=$(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs gap8-autotiler)
# shellcheck disable=SC2086
"$cc" -std=c99 "$here/consumer/relu.c" $flags -o "$tmp/relu_pc"
out=$("$tmp/relu_pc")
[[ $out == "0 0 0 0 1 2 3 4" ]] || { echo "FAIL: the pkg-config build printed '$out'"; exit 1; }
# The installed autotiler builds and runs programs from the install tree alone: its flow
# files name no folder of the build or source tree, and `run` works from a moved prefix with
# no AT_BUILD_DIR (host; gap8-emu too when the GAP8 side was installed).
src=$(cd "$here/../.." && pwd)
share=$prefix/share/gap8-autotiler
[[ -f $share/autotiler_flow.txt ]] || { echo "FAIL: autotiler_flow.txt not installed"; exit 1; }
for f in "$share/autotiler_flow.txt" "$share/gap8/autotiler_flow_gap8.txt"; do
  [[ -f $f ]] || continue
  if grep -F -e "$(cd "$build" && pwd)" -e "$src" "$f"; then
    echo "FAIL: $f names the build or source tree"; exit 1
  fi
done
mv "$prefix" "$tmp/moved"
moved=$tmp/moved
cp "$here/consumer/tiny.yaml" "$tmp/tiny.yaml"
targets=(host)
[[ -f $moved/share/gap8-autotiler/gap8/autotiler_flow_gap8.txt ]] && targets+=(emu)
for t in "${targets[@]}"; do
  for api in rt pmsis; do
    out=$(cd "$tmp" && env -u AT_BUILD_DIR -u AT_GAP8_EMU "$moved/bin/autotiler" run tiny.yaml \
          --target "$t" --api "$api" 2>&1) ||
      { echo "$out"; echo "FAIL: installed run --target $t --api $api"; exit 1; }
    grep -q "bit-exact" <<<"$out" ||
      { echo "$out"; echo "FAIL: run --target $t --api $api printed no match"; exit 1; }
  done
done
echo "install test: 1 passed, 0 failed (installed run: ${targets[*]})"
