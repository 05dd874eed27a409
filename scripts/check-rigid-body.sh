#!/usr/bin/env bash
# The rigid-body acceptance check: train-1 with the hand-tuned gains flown kinematically
# and under rigid-body dynamics. The rigid-body run must complete its 6000 steps with no
# crash and no collision, write tracking.png, and cover the fire within 0.05 of the
# kinematic run. It is paid for by physical energy (the default for rigid-body runs): it
# must write energy.png and trajectory.csv's power_w, soc and voltage_v, and its batteries
# must end between empty and full with a mean power between the calibrated level-flight and
# climb powers. Expects a built tree (scripts/setup.sh build). About a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d)}
build/app/firetrack simulate --scenario train-1 --gains models/gains/hand-tuned.yaml --out "$out/kinematic"
build/app/firetrack simulate --scenario train-1 --gains models/gains/hand-tuned.yaml --dynamics rigid-body \
  --out "$out/rigid-body"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
kin = json.load(open(os.path.join(out, "kinematic", "metrics.json")))
rb = json.load(open(os.path.join(out, "rigid-body", "metrics.json")))
problems = []
if rb["dynamics"] != "rigid-body": problems.append("dynamics is " + rb["dynamics"])
if rb["steps"] != 6000: problems.append("steps %d" % rb["steps"])
if rb["crashed"] != 0: problems.append("%d crashed" % rb["crashed"])
if rb["collisions"] != 0: problems.append("%d collisions" % rb["collisions"])
if abs(rb["coverage_final"] - kin["coverage_final"]) > 0.05:
    problems.append("coverage_final %.4f vs kinematic %.4f" % (rb["coverage_final"], kin["coverage_final"]))
if not os.path.getsize(os.path.join(out, "rigid-body", "tracking.png")): problems.append("no tracking.png")
if rb["energy_model"] != "physical": problems.append("energy_model is " + rb["energy_model"])
if not os.path.getsize(os.path.join(out, "rigid-body", "energy.png")): problems.append("no energy.png")
with open(os.path.join(out, "rigid-body", "trajectory.csv")) as f:
    header = f.readline().strip().split(",")
    row = dict(zip(header, f.readline().strip().split(",")))
for column in ("power_w", "soc", "voltage_v"):
    if column not in row: problems.append("trajectory.csv has no " + column)
if not 0.0 < rb["energy_remaining_physical"] < 1.0:
    problems.append("physical energy_remaining %.4f" % rb["energy_remaining_physical"])
if not 109.44 < rb["mean_power_w"] < 164.16: problems.append("mean power %.2f W" % rb["mean_power_w"])
print("rigid-body check: coverage_final %.4f (kinematic %.4f), crashed %d, collisions %d, "
      "tracking error %.3f m/s, max tilt %.1f deg, physical RE %.4f (Table I on the same path %.4f), "
      "mean power %.2f W, %.1f s wall" %
      (rb["coverage_final"], kin["coverage_final"], rb["crashed"], rb["collisions"],
       rb["tracking_error_mps"], rb["max_tilt_deg"], rb["energy_remaining_physical"],
       rb["energy_remaining_idealised"], rb["mean_power_w"], rb["wall_time_s"]))
if problems:
    print("rigid-body check FAILED: " + "; ".join(problems)); sys.exit(1)
PY
