"""Shared set-up of the Python tests (docs/python.md): the module comes from the build tree
(PYTHONPATH, set by CTest), the command line from FIRETRACK_BINARY."""
import csv
import json
import os
import subprocess

import pytest

# What depends on the clock, not on the run: left out of every bit-for-bit comparison.
CLOCK_KEYS = ("wall_time_s", "fire_history_s")


def binary():
    path = os.environ.get("FIRETRACK_BINARY")
    if not path or not os.path.exists(path):
        pytest.fail("FIRETRACK_BINARY must name the firetrack executable (CTest sets it)")
    return path


def cli_simulate(tmp_path, *args):
    """Runs `firetrack simulate ARGS --out DIR --no-replay`; returns (metrics dict, trajectory columns)."""
    out = tmp_path / "cli"
    subprocess.run([binary(), "simulate", *args, "--out", str(out), "--no-replay"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    metrics = json.loads((out / "metrics.json").read_text())
    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.reader(f))
    columns = {name: [float(r[c]) for r in rows[1:]] for c, name in enumerate(rows[0])}
    return metrics, columns


def without_clock(metrics):
    m = dict(metrics)
    for key in CLOCK_KEYS:
        m.pop(key, None)
    return m
