#!/usr/bin/env bash
# The calibration acceptance check: `firetrack calibrate` on the shipped airframe must reach
# the paper's 138.24 / 164.16 / 109.44 W within 1 % in Bullet and write calibration.json and
# the calibrated airframe, which must read back. Expects a built tree (scripts/setup.sh
# build). About a second.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d)}
build/app/firetrack calibrate --airframe paper-quad --out "$out/paper-quad.yaml"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
c = json.load(open(os.path.join(out, "calibration.json")))
problems = []
for regime, target in (("hover", 138.24), ("climb", 164.16), ("level", 109.44)):
    got = c["achieved_w"][regime]
    if abs(got - target) > 0.01 * target: problems.append("%s %.4f W (target %.2f)" % (regime, got, target))
print("calibration check: hover %.6f W, climb %.6f W, level %.6f W; fitted %s" %
      (c["achieved_w"]["hover"], c["achieved_w"]["climb"], c["achieved_w"]["level"],
       ", ".join("%s %.6g" % (k, v) for k, v in c["fitted"].items())))
if problems:
    print("calibration check FAILED: " + "; ".join(problems)); sys.exit(1)
PY
# The written airframe is a valid airframe: fly it briefly.
build/app/firetrack simulate --scenario train-1 --gains hand-tuned --uavs 2 --steps 20 --dynamics rigid-body \
  --airframe "$out/paper-quad.yaml" --out "$out/fly" > /dev/null 2>&1
echo "calibration check: the calibrated airframe flies"
