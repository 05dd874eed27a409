#!/usr/bin/python3
"""docs/model.md's field-mode figure: one UAV's horizontal setpoint heading and step-end tilt
over 60 steps of two rigid-body runs, the paper's field and the smooth one.

Usage: scripts/figures/field_modes.py PAPER_RUN_DIR SMOOTH_RUN_DIR OUT.png [UAV] [FIRST_STEP]
Each RUN_DIR is a `firetrack simulate --dynamics rigid-body` output (its trajectory.csv).
Needs Debian's python3-numpy, python3-pandas and python3-matplotlib; only this docs figure
uses matplotlib (the build, the tests and the main job do not).
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd


def series(run_dir, uav, first, count):
    t = pd.read_csv(f"{run_dir}/trajectory.csv")
    u = t[(t.uav == uav) & (t.step >= first) & (t.step < first + count)]
    heading = np.degrees(np.arctan2(u.vy_sp_mps, u.vx_sp_mps))
    speed = np.hypot(u.vx_sp_mps, u.vy_sp_mps)
    return u.step.values, heading.values, speed.values, u.tilt_deg.values


def main():
    paper_dir, smooth_dir, out = sys.argv[1:4]
    uav = int(sys.argv[4]) if len(sys.argv) > 4 else 0
    first = int(sys.argv[5]) if len(sys.argv) > 5 else 1500
    count = 60
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for run_dir, label, colour in ((paper_dir, "field_mode: paper", "tab:red"),
                                   (smooth_dir, "field_mode: smooth", "tab:blue")):
        k, heading, speed, tilt = series(run_dir, uav, first, count)
        axes[0].plot(k, heading, "o-", ms=3, lw=1, color=colour, label=label)
        axes[1].plot(k, speed, "o-", ms=3, lw=1, color=colour, label=label)
        axes[2].plot(k, tilt, "o-", ms=3, lw=1, color=colour, label=label)
    axes[0].set_ylabel("setpoint heading [deg]\n(CCW from east; +-180 is one direction)")
    axes[0].set_ylim(-180, 180)
    axes[0].set_yticks([-180, -90, 0, 90, 180])
    axes[1].set_ylabel("setpoint speed [m/s]")
    axes[1].axhline(5.0, color="grey", lw=0.8, ls="--")
    axes[1].text(first + 0.5, 4.85, "saturation 5 m/s", color="grey", fontsize=8, va="top")
    axes[2].set_ylabel("tilt at step end [deg]")
    axes[2].axhline(35.0, color="grey", lw=0.8, ls="--")
    axes[2].text(first + 0.5, 34.0, "tilt limit 35 deg", color="grey", fontsize=8, va="top")
    axes[2].set_xlabel("step k (1 s each)")
    for a in axes:
        a.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=9, ncol=2)
    fig.suptitle(f"UAV {uav}, steps {first}-{first + count - 1}: train-1, 15 UAVs, paper-balanced gains, "
                 "rigid body (paper-quad, jerk-limited shaping)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
