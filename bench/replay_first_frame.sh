#!/usr/bin/env bash
# How long a replay takes to show its first frame (issue 14: under 2 s for 15 UAVs x 6000
# steps on this machine; issue 26: also for a comparison page and for 120 UAVs x 6000 steps),
# and its size. Flies train-1 for 6000 steps with 15 UAVs, kinematic and rigid body (physical
# energy), puts the two on one comparison page (firetrack replay A B --out), flies train-3 with
# 120 UAVs, and opens the four pages in headless Chromium ROUNDS times (default 3) through the
# browser tests' harness, which holds each first frame to 2 s
# (tests/browser/replay_browser_test.py, check 7). Prints every figure, each marked
# PASS or FAIL against the target; like the other benchmarks it fails only when it cannot
# measure (a failed run or browser start), not on a slow figure.
# Usage: bench/replay_first_frame.sh FIRETRACK_BINARY [ROUNDS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
binary=$1
rounds=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$binary" simulate --scenario train-1 --gains hand-tuned --out "$work/kinematic" 2>/dev/null
"$binary" simulate --scenario train-1 --gains hand-tuned --dynamics rigid-body --out "$work/rigid" 2>/dev/null
"$binary" replay "$work/kinematic" "$work/rigid" --out "$work/compare/replay.html" 2>/dev/null
"$binary" simulate --scenario train-3 --gains hand-tuned --uavs 120 --out "$work/large" 2>/dev/null
for f in kinematic rigid compare large; do
  echo "replay_first_frame: $f replay.html $(stat -c %s "$work/$f/replay.html") bytes"
done
for ((r = 1; r <= rounds; ++r)); do
  python3 "$here/../tests/browser/replay_browser_test.py" --kinematic "$work/kinematic/replay.html" \
    --rigid "$work/rigid/replay.html" --compare "$work/compare/replay.html" --large "$work/large/replay.html" \
    --first-frame-only --first-frame-limit-ms 2000 > "$work/log.txt" 2>&1 || true
  grep -q "7 first frame" "$work/log.txt" || { cat "$work/log.txt"; exit 1; }
  grep "7 first frame" "$work/log.txt" |
    sed -E 's/^(PASS|FAIL) +([a-z-]+) +7 first frame +firstFrameMs ([0-9]+) ms.*/replay_first_frame: round '"$r"' \2: firstFrameMs \3 ms (\1)/'
done
