#!/usr/bin/python3
"""Python's cost over the C++ it calls (docs/python.md, "Measured"), every ratio measured side
by side in this one process (runs interleaved, medians), on the machine it runs on.

1. simulate: a 6000-step kinematic run of train-1 with 15 UAVs and its trajectory, each the
   first run of a fresh process, the Python one in a child interpreter: simulate()'s time
   against (a) the work the CLI does for it (its metrics.json fire_history_s + wall_time_s:
   the same fire history and run; target: under 2 % more), (b) the same work inside the
   Python run (what the Python layer adds: reading the inputs, the metrics' JSON, the
   trajectory's arrays), (c) the CLI's whole process (start-up, reading, writing
   metrics.json and trajectory.csv); and the run loops alone (wall_time_s of each).
2. The environment, 15 UAVs: a Python loop of field_action() and step() against the same
   steps in C++ (Env._fly_field: the field's commands, the step and its observation, no
   Python), kinematic and rigid body, single and vectorised. Target: at most 10 % more.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_benchmark.py build/app/firetrack [--quick]
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import firetrack

QUICK = "--quick" in sys.argv
BINARY = next(a for a in sys.argv[1:] if not a.startswith("--"))
REPEATS = 3 if QUICK else 7


def median(values):
    return statistics.median(values)


PROBE = """
import json, sys, time
import firetrack
start = time.perf_counter()
run = firetrack.simulate("train-1", "hand-tuned", uavs=15, steps=6000, dynamics="kinematic",
                         trajectory=sys.argv[1] == "1")
total = time.perf_counter() - start
print(json.dumps({"total": total, "work": run.metrics["fire_history_s"] + run.metrics["wall_time_s"],
                  "loop": run.metrics["wall_time_s"]}))
"""


def simulate_overhead():
    # Each side's first run in a fresh process: a process's first fire history pays for the
    # first touch of its memory (tens of ms here), later ones do not, so a warm Python run
    # against a cold CLI run would flatter Python.
    py_total, py_work, py_loop, cli_work, cli_process, cli_loop = [], [], [], [], [], []
    bare_total, bare_work = [], []
    env = dict(os.environ)
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(REPEATS):
            out = os.path.join(tmp, f"r{i}")
            start = time.perf_counter()
            subprocess.run([BINARY, "simulate", "--scenario", "train-1", "--gains", "hand-tuned", "--uavs", "15",
                            "--steps", "6000", "--no-replay", "--out", out], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            cli_process.append(time.perf_counter() - start)
            m = json.load(open(os.path.join(out, "metrics.json")))
            cli_work.append(m["fire_history_s"] + m["wall_time_s"])
            cli_loop.append(m["wall_time_s"])
            probe = json.loads(subprocess.run([sys.executable, "-c", PROBE, "1"], check=True, capture_output=True,
                                              text=True, env=env).stdout)
            py_total.append(probe["total"])
            py_work.append(probe["work"])
            py_loop.append(probe["loop"])
            bare = json.loads(subprocess.run([sys.executable, "-c", PROBE, "0"], check=True, capture_output=True,
                                             text=True, env=env).stdout)
            bare_total.append(bare["total"])
            bare_work.append(bare["work"])
    t_py, t_work, t_proc, t_in = median(py_total), median(cli_work), median(cli_process), median(py_work)
    print(f"simulate train-1, 15 UAVs, 6000 steps, kinematic, trajectory kept; each the first run of a fresh "
          f"process ({REPEATS} of each, interleaved, medians):")
    print(f"  Python simulate()                  {t_py * 1e3:8.1f} ms")
    print(f"  CLI's fire history + run           {t_work * 1e3:8.1f} ms   Python overhead {100 * (t_py / t_work - 1):+6.2f} %  (target < 2 %)")
    print(f"  the same work in the Python run    {t_in * 1e3:8.1f} ms   the Python layer adds {100 * (t_py / t_in - 1):+6.2f} %"
          f" (inputs, JSON, trajectory arrays)")
    print(f"  without the trajectory: simulate() {median(bare_total) * 1e3:8.1f} ms, its work {median(bare_work) * 1e3:.1f} ms:"
          f" the Python layer adds {100 * (median(bare_total) / median(bare_work) - 1):+6.2f} %")
    print(f"  CLI process (start, read, write)   {t_proc * 1e3:8.1f} ms   Python / CLI process {t_py / t_proc:6.3f}")
    print(f"  run loop alone: Python {median(py_loop) * 1e3:.1f} ms, CLI {median(cli_loop) * 1e3:.1f} ms"
          f"   ratio {median(py_loop) / median(cli_loop):6.3f}")


def env_loop(env, gains):
    env.reset(seed=0)
    start = time.perf_counter()
    steps = 0
    while True:
        *_, terminated, truncated, _ = env.step(env.field_action(gains))
        steps += 1
        if terminated or truncated:
            return steps, time.perf_counter() - start


def env_native(env, gains):
    env.reset(seed=0)
    start = time.perf_counter()
    steps = env._fly_field(gains)
    return steps, time.perf_counter() - start


def env_overhead(dynamics, steps):
    env = firetrack.Env("train-1", uavs=15, steps=steps, dynamics=dynamics, gains="hand-tuned")
    env_loop(env, None)  # warm
    py, cpp = [], []
    for _ in range(REPEATS):
        n, t = env_loop(env, None)
        py.append(t / n)
        n, t = env_native(env, None)
        cpp.append(t / n)
    t_py, t_cpp = median(py), median(cpp)
    print(f"Env {dynamics}, 15 UAVs, {steps} steps: Python loop {1 / t_py:9.0f} steps/s "
          f"({15 / t_py:9.0f} drone-steps/s), C++ loop {1 / t_cpp:9.0f} steps/s; "
          f"env costs {100 * (t_py / t_cpp - 1):+6.2f} % more (target <= 10 %)")


def vector_overhead(dynamics, steps, k, threads):
    venv = firetrack.VectorEnv("train-1", k, threads=threads, uavs=15, steps=steps, dynamics=dynamics,
                               gains="hand-tuned")
    py, cpp = [], []
    for _ in range(REPEATS):
        venv.reset(seed=0)
        start = time.perf_counter()
        for _ in range(steps):
            venv.step(venv.field_actions())
        py.append((time.perf_counter() - start) / steps)
        venv.reset(seed=0)
        start = time.perf_counter()
        venv._fly_field(None, steps)
        cpp.append((time.perf_counter() - start) / steps)
    t_py, t_cpp = median(py), median(cpp)
    print(f"VectorEnv {dynamics}, {k} x 15 UAVs on {threads} threads, {steps} steps: Python loop "
          f"{k / t_py:9.0f} env-steps/s ({15 * k / t_py:9.0f} drone-steps/s), C++ loop {k / t_cpp:9.0f} env-steps/s; "
          f"costs {100 * (t_py / t_cpp - 1):+6.2f} % more (target <= 10 %)")


if __name__ == "__main__":
    print(f"python_benchmark: {os.uname().nodename}, {os.cpu_count()} cores, Python {sys.version.split()[0]}")
    simulate_overhead()
    env_overhead("kinematic", 2000 if QUICK else 6000)
    env_overhead("rigid-body", 100 if QUICK else 300)
    vector_overhead("kinematic", 1000 if QUICK else 3000, 4, 2)
    vector_overhead("rigid-body", 50 if QUICK else 150, 4, 2)
