#!/usr/bin/env python3
"""Predicted parallel efficiency of firetrack's MPI master-worker executor (docs/cluster.md).

A small discrete-event simulation of what exec::MpiExecutor does with one batch after
another (docs/design.md section 16):
  - rank 0 is the master and runs no job once there are workers; it handles one message at a
    time and spends `overhead` seconds of its own per job (receive a result, send the next
    index); a job index goes out as soon as a worker slot is free and the master is, and the
    slot idles for `latency` seconds per job (its result's trip to rank 0 and the next index's
    trip back, with each side's poll);
  - jobs go out in index order (the batch puts its longest first when it knows them);
  - every batch ends with a barrier: rank 0 sends all results to every worker, which costs
    `broadcast` seconds per worker, and the next batch starts when the last result is back
    (a generation of NSGA-II, a block of study rows);
  - between batches every rank does the same short serial work (`serial` seconds: pagmo's
    generation step, the study's bookkeeping), and once, before the first batch, builds the
    fires (`setup` seconds; each rank builds its own, in parallel).
Efficiency = total job time / (ranks x wall time): the share of the allocated cores spent in
jobs, counting rank 0's core as allocated (one rank per core).

Usage: cluster_efficiency.py [--table] (the docs' table) or with --jobs/--cost/... for one
workload. Costs are seconds of one core, measured on the 2-core EPYC VM (docs/cluster.md).
"""

import argparse
import heapq
import math
import random


def simulate(n_jobs, cost, spread, batches, ranks, threads, overhead, broadcast, serial, setup, latency=1e-3, seed=1):
    """Wall time and efficiency of `batches` batches of `n_jobs` jobs on `ranks` ranks."""
    rng = random.Random(seed)
    workers = max(1, ranks - 1)
    slots = workers * threads if ranks > 1 else threads
    wall = setup
    busy = 0.0
    for _ in range(batches):
        costs = [cost * (1.0 + spread * (2.0 * rng.random() - 1.0)) for _ in range(n_jobs)]
        busy += sum(costs)
        free = [wall] * slots  # when each slot is next free
        heapq.heapify(free)
        master = wall           # when rank 0 is next free
        end = wall
        for c in costs:
            slot_free = heapq.heappop(free)
            start = max(slot_free, master) + (overhead if ranks > 1 else 0.0)
            master = start
            # The slot idles for the round trip: its result to rank 0, the next index back.
            finish = start + c + (latency if ranks > 1 else 0.0)
            end = max(end, finish)
            heapq.heappush(free, finish)
        wall = end + (broadcast * workers if ranks > 1 else 0.0) + serial
    return wall, busy / (ranks * wall)


WORKLOADS = [
    # name, jobs per batch, cost [s], spread, batches, setup [s]
    ("evolve, paper (kinematic: 20 x 3 jobs of 0.2 s, 21 generations)", 60, 0.2, 0.3, 21, 0.6),
    ("evolve, physical.yaml (rigid body: 12 x 3 jobs of 12 s, 11 generations)", 36, 12.0, 0.3, 11, 0.6),
    ("evolve, paper size under physics (20 x 3 jobs of 25 s, 21 generations)", 60, 25.0, 0.3, 21, 0.6),
    ("evolve, population 200 under physics (200 x 3 jobs of 25 s, 21 generations)", 600, 25.0, 0.3, 21, 0.6),
]


def study_block_rows(groups, group_rows, jobs_per_row, slots):
    """app/study.cpp's BlockRows: whole groups (a Morris trajectory), at least 4 runs per worker
    slot and at most 200 checkpoints."""
    group_jobs = group_rows * jobs_per_row
    per_block = max(1, math.ceil(4 * slots / group_jobs), math.ceil(groups / 200))
    return min(per_block, groups) * group_rows


def table(overhead, broadcast, serial, latency):
    ranks_list = [8, 16, 32, 64, 128, 256]
    print("| workload | " + " | ".join(f"{r} ranks" for r in ranks_list) + " |")
    print("| --- | " + " | ".join("---" for _ in ranks_list) + " |")
    for name, n, cost, spread, batches, setup in WORKLOADS:
        cells = []
        for r in ranks_list:
            _, eff = simulate(n, cost, spread, batches, r, 1, overhead, broadcast, serial, setup, latency)
            cells.append(f"{100 * eff:.0f} %")
        print(f"| {name} | " + " | ".join(cells) + " |")
    # physical-morris at 20 trajectories: 8 factors, so groups of 9 rows, 3 runs per row of 25 s.
    cells = []
    for r in ranks_list:
        rows = 20 * 9
        block = study_block_rows(20, 9, 3, r - 1)
        _, eff = simulate(block * 3, 25.0, 0.3, math.ceil(rows / block), r, 1, overhead, broadcast, serial, 0.6,
                          latency)
        cells.append(f"{100 * eff:.0f} %")
    print("| sensitivity, Morris under physics (20 trajectories x 9 rows x 3 runs of 25 s) | " +
          " | ".join(cells) + " |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--table", action="store_true", help="print the docs' table for 8-256 ranks")
    p.add_argument("--jobs", type=int, default=60, help="jobs per batch")
    p.add_argument("--cost", type=float, default=0.2, help="mean job cost [s]")
    p.add_argument("--spread", type=float, default=0.3, help="job costs uniform in cost x (1 +- spread)")
    p.add_argument("--batches", type=int, default=21, help="batches (generations, study blocks)")
    p.add_argument("--ranks", type=int, nargs="+", default=[2, 3], help="rank counts")
    p.add_argument("--threads", type=int, default=1, help="jobs at once per worker rank")
    p.add_argument("--overhead", type=float, default=1e-4, help="rank 0's time per job [s]")
    p.add_argument("--latency", type=float, default=1e-3, help="a worker slot's idle time per job [s]")
    p.add_argument("--broadcast", type=float, default=1e-4, help="sending a batch's results to one worker [s]")
    p.add_argument("--serial", type=float, default=0.01, help="serial work between batches [s]")
    p.add_argument("--setup", type=float, default=0.6, help="fires built before the first batch [s]")
    a = p.parse_args()
    if a.table:
        table(a.overhead, a.broadcast, a.serial, a.latency)
        return
    for r in a.ranks:
        wall, eff = simulate(a.jobs, a.cost, a.spread, a.batches, r, a.threads, a.overhead, a.broadcast, a.serial,
                             a.setup, a.latency)
        print(f"ranks={r} wall_s={wall:.3f} efficiency={eff:.3f} evals_per_s={a.jobs * a.batches / wall:.3f}")


if __name__ == "__main__":
    main()
