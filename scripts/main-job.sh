#!/usr/bin/env bash
# Sets up (scripts/setup.sh), builds and runs the main job: for now `firetrack simulate` of
# the train-1 scenario with the hand-tuned gains, into out/ (or the directory given).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
out=${1:-out/train-1}
build/app/firetrack simulate --scenario train-1 --gains hand-tuned --out "$out"
echo "main job: results in $out (metrics.json, trajectory.csv, final.png, final.svg)"
