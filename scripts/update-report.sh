#!/usr/bin/env bash
# Refreshes the checked-in design-space report, docs/report (report.html, report.json), from
# DroNet with the released weights: the one script that rewrites it (scripts/main.sh writes
# its report to build/report). Needs ../shared/pulp-dronet-v1 and a build (scripts/build.sh
# build). Review the diff before committing it; ExploreCli.DronetReportIsTheCheckedInOne
# checks that the committed report is what this command writes.
set -euo pipefail
cd "$(dirname "$0")/.."
data=../shared/pulp-dronet-v1
if [[ ! -d "$data/weights" ]]; then
  echo "update-report: $data not found: the report is made from the released weights" >&2
  exit 1
fi
build/autotiler/cli/autotiler explore graphs/dronet.yaml --weights "$data/weights" \
  --input "$data/frame_22.pgm" --min-fps closed-loop --max-power-mw 100 -o docs/report
