#!/usr/bin/python3
"""A rigid-body run's tracks and tilt plotted with matplotlib (docs/python.md, "A trajectory
with matplotlib"). Needs python3-matplotlib (not a firetrack dependency).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_trajectory.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import firetrack  # noqa: E402

if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "trajectory.png"
    runs = {mode: firetrack.simulate("train-2", "hand-tuned", uavs=6, steps=400, dynamics="rigid-body",
                                     field_mode=mode) for mode in ("paper", "smooth")}
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    for ax, (mode, run) in zip(axes[:2], runs.items()):
        t = run.trajectory
        for uav in np.unique(t["uav"]):
            rows = t["uav"] == uav
            ax.plot(t["x_m"][rows], t["y_m"][rows], lw=0.9)
            ax.plot(t["x_m"][rows][-1], t["y_m"][rows][-1], "k.", ms=5)
        ax.set_title(f"field_mode {mode}: tracks of 6 UAVs, 400 s (dots: end)")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
    ax = axes[2]
    for mode, run in runs.items():
        t = run.trajectory
        per_step = t["tilt_deg"].reshape(-1, 6).mean(axis=1)
        ax.plot(np.arange(1, len(per_step) + 1), per_step, lw=0.9,
                label=f"{mode}: mean power {run.metrics['mean_power_w']:.1f} W")
    ax.set_title("fleet-mean tilt at each step's end")
    ax.set_xlabel("step (1 s)")
    ax.set_ylabel("tilt [deg]")
    ax.set_ylim(0, 1.45 * max(ax.get_ylim()[1], 1.0))
    ax.legend(loc="upper right")
    fig.suptitle("firetrack.simulate('train-2', 'hand-tuned', uavs=6, steps=400, dynamics='rigid-body')")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
