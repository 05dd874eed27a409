"""firetrack.Study: the SALib problem and design are the command line's files, evaluate and
analyze give results.csv's and indices.csv's numbers, a SALib user can map the design back to
SALib's unit coordinates through problem.json's dists, and the Ishigami indices are the
analytic ones."""
import csv
import math
import subprocess

import numpy as np
import pytest

import firetrack
from conftest import binary


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def number(text):
    return {"true": 1.0, "false": 0.0}.get(text, None) if text in ("true", "false") else float(text)


def test_the_design_outputs_and_indices_are_the_clis_files_bit_for_bit(tmp_path):
    out = tmp_path / "gm"
    subprocess.run([binary(), "sensitivity", "--study", "gains-morris", "--trajectories", "2", "--steps", "30",
                    "--threads", "2", "--out", str(out)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    study = firetrack.Study("gains-morris", trajectories=2, steps=30)
    header, rows = read_csv(out / "samples.csv")
    assert header == study.parameters
    np.testing.assert_array_equal(study.X, np.array([[float(v) for v in r] for r in rows]))
    y, y_std = study.evaluate(study.X, threads=2, return_std=True)
    header, rows = read_csv(out / "results.csv")
    n = len(study.outputs)
    assert header[1:1 + n] == study.outputs
    np.testing.assert_array_equal(y, np.array([[float(v) for v in r[1:1 + n]] for r in rows]))
    np.testing.assert_array_equal(y_std, np.array([[float(v) for v in r[1 + n:1 + 2 * n]] for r in rows]))
    indices = study.analyze(y, y_std)
    header, rows = read_csv(out / "indices.csv")
    for r in rows:
        record = dict(zip(header, r))
        got = indices[record["output"]]
        i = study.parameters.index(record["parameter"])
        for key in ("mu", "mu_star", "sigma", "mu_star_conf"):
            assert got[key][i] == float(record[key]), (record["output"], record["parameter"], key)
        assert got["noise_floor"] == float(record["noise_floor"])
        assert got["below_noise"][i] == (record["below_noise"] == "true")
    # problem.json is the file the CLI wrote.
    import json
    assert study.problem == json.loads((out / "problem.json").read_text())


def test_problem_jsons_dists_map_the_design_back_onto_morris_levels():
    # SALib's convention (SALib.util.scale_samples): "unif" is lo + u (hi - lo), "logunif" is
    # lo (hi / lo)^u (scipy's loguniform). Inverting each with the problem's bounds must land
    # every Morris coordinate on the grid of num_levels levels {0, 1/(p-1), ..., 1}.
    study = firetrack.Study("gains-morris", trajectories=3, steps=20)
    p = study.problem
    assert p["num_vars"] == len(p["names"]) == len(p["bounds"]) == len(p["dists"]) == study.X.shape[1]
    assert set(p["dists"]) == {"unif", "logunif"}
    levels = p["salib"]["analyze"]["kwargs"]["num_levels"] if "analyze" in p["salib"] else 4
    u = np.empty_like(study.X)
    for j, ((lo, hi), dist) in enumerate(zip(p["bounds"], p["dists"])):
        x = study.X[:, j]
        u[:, j] = np.log(x / lo) / math.log(hi / lo) if dist == "logunif" else (x - lo) / (hi - lo)
    grid = u * (levels - 1)
    np.testing.assert_allclose(grid, np.round(grid), atol=1e-9)
    # A linear rescale of a log factor would miss the grid (the 0.26 error SALib users met).
    j = p["dists"].index("logunif")
    lo, hi = p["bounds"][j]
    linear = (study.X[:, j] - lo) / (hi - lo) * (levels - 1)
    assert np.abs(linear - np.round(linear)).max() > 0.05


def test_ishigamis_sobol_indices_are_the_analytic_ones():
    # Ishigami and Homma (1990), a = 7, b = 0.1: V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
    # S1 = (1/2 (1 + b pi^4/5)^2, a^2/8, 0) / V; ST3 = (8 b^2 pi^8 / 225) / V + 0 (x3 acts with x1 only).
    a, b = 7.0, 0.1
    v1 = 0.5 * (1 + b * math.pi ** 4 / 5) ** 2
    v2 = a * a / 8
    v13 = b * b * math.pi ** 8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    s1 = np.array([v1, v2, 0.0]) / v
    st = np.array([v1 + v13, v2, v13]) / v
    study = firetrack.Study("ishigami-sobol")
    got = study.analyze(study.evaluate(study.X))["y"]
    assert np.all(np.abs(got["S1"] - s1) < 3 * got["S1_conf"] + 1e-3)
    assert np.all(np.abs(got["ST"] - st) < 3 * got["ST_conf"] + 1e-3)


def test_evaluate_takes_a_sample_of_ones_own_and_refuses_values_outside_the_bounds():
    study = firetrack.Study("gains-morris", trajectories=2, steps=20, replicates=1)
    rng = np.random.default_rng(3)
    lo = np.array([b[0] for b in study.problem["bounds"]])
    hi = np.array([b[1] for b in study.problem["bounds"]])
    x = lo + rng.random((4, len(lo))) * (hi - lo)
    y = study.evaluate(x)
    assert y.shape == (4, len(study.outputs)) and np.all((y >= 0) & (y <= 1))
    again = study.evaluate(x[2:3])
    np.testing.assert_array_equal(again, y[2:3])  # a row's outputs do not depend on its neighbours
    x[1, 3] = hi[3] * 2
    with pytest.raises(firetrack.InputError) as e:
        study.evaluate(x)
    assert e.value.key == study.parameters[3] and "row 1" in str(e.value)
    with pytest.raises(firetrack.InputError):
        study.evaluate(np.zeros((2, 3)))
    with pytest.raises(firetrack.InputError):
        firetrack.Study("gains-morris", base_samples=8)  # a Sobol size for a Morris study


def test_run_writes_the_study_and_a_resume_of_it_changes_nothing(tmp_path):
    study = firetrack.Study("ishigami-sobol", base_samples=16)
    lines = []
    files = study.run(tmp_path / "s", say=lines.append)
    assert any(f.endswith("indices.csv") for f in files) and lines
    before = {f: open(f, "rb").read() for f in files}
    study.run(tmp_path / "s", resume=True, say=lines.append)
    assert {f: open(f, "rb").read() for f in files} == before


def test_ctrl_c_stops_a_study_between_blocks_and_resume_finishes_it_with_the_same_bits(tmp_path):
    import os
    import signal
    import threading
    kwargs = dict(trajectories=4, steps=1500)
    study = firetrack.Study("gains-morris", **kwargs)
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        study.run(tmp_path / "stopped", threads=2, say=lambda line: None)
    timer.join()
    assert (tmp_path / "stopped" / "checkpoint.txt").exists()
    assert not (tmp_path / "stopped" / "results.csv").exists()
    study.run(tmp_path / "stopped", threads=2, resume=True, say=lambda line: None)
    firetrack.Study("gains-morris", **kwargs).run(tmp_path / "whole", threads=1, say=lambda line: None)
    for name in ("results.csv", "indices.csv", "samples.csv"):
        assert (tmp_path / "stopped" / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name
