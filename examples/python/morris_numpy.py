#!/usr/bin/python3
"""A Morris study of the potential field's gains, analysed by hand with numpy and compared with
firetrack's own analysis (docs/python.md, "A Morris study analysed with numpy").

    PYTHONPATH=build/python /usr/bin/python3 examples/python/morris_numpy.py
"""
import numpy as np

import firetrack


def to_unit(X, problem):
    """The design back in SALib's unit coordinates, through problem.json's dists."""
    U = np.empty_like(X)
    for j, ((lo, hi), dist) in enumerate(zip(problem["bounds"], problem["dists"])):
        U[:, j] = np.log(X[:, j] / lo) / np.log(hi / lo) if dist == "logunif" else (X[:, j] - lo) / (hi - lo)
    return U


def elementary_effects(U, y, k):
    """Per trajectory (k + 1 rows, one factor moved per row): EE_i = dy / du_i."""
    effects = np.full((len(U) // (k + 1), k), np.nan)
    for t in range(len(effects)):
        rows = slice(t * (k + 1), (t + 1) * (k + 1))
        du, dy = np.diff(U[rows], axis=0), np.diff(y[rows])
        moved = np.argmax(np.abs(du), axis=1)  # the one factor each step moves
        effects[t, moved] = dy / du[np.arange(k), moved]
    return effects


if __name__ == "__main__":
    study = firetrack.Study("gains-morris", trajectories=6, steps=600)
    k, out = len(study.parameters), study.outputs.index("coverage_mean")
    print(f"{study.name}: {study.X.shape[0]} points x {len(study.problem['names'])} parameters, "
          f"outputs {study.outputs}")
    Y, Y_std = study.evaluate(study.X, return_std=True)
    ee = elementary_effects(to_unit(study.X, study.problem), Y[:, out], k)
    mu_star = np.abs(ee).mean(axis=0)
    theirs = study.analyze(Y, Y_std)["coverage_mean"]
    print(f"{'parameter':12s} {'mu* (numpy)':>12s} {'mu* (firetrack)':>16s} {'sigma':>9s}  below noise")
    for i in np.argsort(-mu_star):
        print(f"{study.parameters[i]:12s} {mu_star[i]:12.5f} {theirs['mu_star'][i]:16.5f} "
              f"{ee[:, i].std(ddof=1):9.5f}  {theirs['below_noise'][i]}")
    print(f"largest difference between the two mu*: {np.max(np.abs(mu_star - theirs['mu_star'])):.2e}; "
          f"noise floor {theirs['noise_floor']:.5f}")
