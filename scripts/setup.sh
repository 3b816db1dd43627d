#!/usr/bin/env bash
# Installs the Debian packages the project builds and tests with. Idempotent: when every
# package is already there it prints nothing and touches nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3
  clang libclang-rt-14-dev clang-format
  libyaml-cpp-dev nlohmann-json3-dev libeigen3-dev libnlopt-cxx-dev liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev libelf-dev libjpeg62-turbo-dev libpng-dev
  libonnx-dev libprotobuf-dev libonnx-testdata python3-onnx
  gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf qemu-user
)
# Chromium is only needed by the report's screenshot test.
if [[ "${AT_WITH_BROWSER:-0}" == 1 ]]; then packages+=(chromium); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi
