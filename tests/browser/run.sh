#!/usr/bin/env bash
# The replay's browser tests (docs/design.md section 18), run by CTest: flies a whole 6000-step
# kinematic run of train-1 (the size of a real replay) and a short rigid-body one with
# physical energy, a comparison page of two runs and a 120-UAV page, then opens them in headless Chromium
# (tests/browser/replay_browser_test.py). Usage: run.sh FIRETRACK_BINARY [SCREENSHOT_DIR]
# The first frame is held to 10 s here, a guard against a page that stalls: a test on a
# loaded CI machine is no place for the 2 s target, which bench/replay_first_frame.sh measures.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
binary=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$binary" simulate --scenario train-1 --gains hand-tuned --out "$work/kinematic" 2>"$work/kinematic.log" ||
  { cat "$work/kinematic.log"; exit 1; }
"$binary" simulate --scenario train-1 --gains hand-tuned --dynamics rigid-body --steps 600 \
  --out "$work/rigid" 2>"$work/rigid.log" || { cat "$work/rigid.log"; exit 1; }
# A comparison of the rigid-body run with a kinematic one of the same length, and the
# largest page the size rule must hold under 25 MiB: 120 UAVs x 6000 steps.
"$binary" simulate --scenario train-1 --gains hand-tuned --steps 600 --no-replay \
  --out "$work/kinematic-600" 2>"$work/k600.log" || { cat "$work/k600.log"; exit 1; }
"$binary" replay "$work/kinematic-600" "$work/rigid" --out "$work/compare/compare.html" 2>"$work/compare.log" ||
  { cat "$work/compare.log"; exit 1; }
"$binary" simulate --scenario train-3 --gains hand-tuned --uavs 120 --out "$work/large" 2>"$work/large.log" ||
  { cat "$work/large.log"; exit 1; }
args=(--kinematic "$work/kinematic/replay.html" --rigid "$work/rigid/replay.html" --compare "$work/compare/compare.html"
      --large "$work/large/replay.html" --first-frame-limit-ms "${FIRETRACK_FIRST_FRAME_LIMIT_MS:-10000}")
[ -n "${2:-}" ] && args+=(--screenshot-dir "$2")
exec python3 "$here/replay_browser_test.py" "${args[@]}"
