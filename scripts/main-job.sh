#!/usr/bin/env bash
# Sets up (scripts/setup.sh), builds and runs the main job: `firetrack reproduce`, the
# paper's whole experiment on the embedded defaults, into out/reproduce (or the directory
# given). report.md says how long each part took.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
out=${1:-out/reproduce}
build/app/firetrack reproduce --out "$out"
echo "main job: report in $out/report.md"
