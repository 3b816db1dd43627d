#!/usr/bin/env bash
# The main job: sets up, builds, and runs DroNet through the whole flow — the layer table,
# the bit-exact reference run, tiling, the L2 plan, code generation, the run on the GAP8
# emulator (and natively on the host) with the per-layer cycle table, and the design-space
# report. Uses the released weights in ../shared/pulp-dronet-v1 when present, synthetic
# weights otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh build
at=build/autotiler/cli/autotiler
graph=graphs/dronet.yaml
data=../shared/pulp-dronet-v1
args=()
if [[ -d "$data/weights" ]]; then
  args=(--weights "$data/weights" --input "$data/frame_22.pgm")
else
  echo "main: $data not found: running with synthetic weights and input"
  graph=graphs/dronet_synthetic.yaml
fi

step() { echo; echo "== $*"; }
step "autotiler info $graph"
"$at" info "$graph"
if [[ -d "$data/weights" ]]; then
  step "autotiler ref (reference executor, bit-exact)"
  "$at" ref "$graph" "${args[@]}"
fi
if "$at" --help 2>&1 | grep -q '^ *tile'; then
  step "autotiler tile"
  "$at" tile "$graph"
  step "autotiler plan"
  "$at" plan "$graph"
  step "autotiler run --target emu"
  "$at" run "$graph" "${args[@]}" --target emu
  step "autotiler run --target host"
  "$at" run "$graph" "${args[@]}" --target host
fi
if "$at" --help 2>&1 | grep -q '^ *explore'; then
  # The report goes to the build folder: this script writes no tracked file. The checked-in
  # example, docs/report, is refreshed by scripts/update-report.sh. The frame rate required
  # is the closed loop's (stop within 4 m at 4 m/s, the paper's experiment).
  report=build/report
  step "autotiler explore (design-space report)"
  "$at" explore "$graph" "${args[@]}" --min-fps closed-loop --max-power-mw 100 -o "$report"
  echo "report: $report/report.html"
fi
