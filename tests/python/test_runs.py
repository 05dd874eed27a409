"""firetrack.simulate and run_batch against the command line's files, bit for bit, and their
errors. The CLI's metrics.json and trajectory.csv print every number in its shortest
round-trip form, so parsing them gives the very doubles the run computed."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import firetrack
from conftest import cli_simulate, without_clock


def expect_same_trajectory(py, cli):
    assert list(py.keys()) == list(cli.keys())
    for name, values in cli.items():
        a = py[name]
        # step and uav are whole numbers (int32 views of the run's rows), the rest float64
        assert a.dtype == (np.int32 if name in ("step", "uav") else np.float64) and a.shape == (len(values),), name
        # bit for bit: NaN (the idealised runs' voltage_v) equal to NaN
        np.testing.assert_array_equal(a, np.array(values), err_msg=name)


def test_a_kinematic_run_is_the_clis_bits(tmp_path):
    run = firetrack.simulate("train-1", "hand-tuned", uavs=15, steps=1500, dynamics="kinematic")
    metrics, columns = cli_simulate(tmp_path, "--scenario", "train-1", "--gains", "hand-tuned", "--uavs", "15",
                                    "--steps", "1500")
    assert without_clock(run.metrics) == without_clock(metrics)
    expect_same_trajectory(run.trajectory, columns)
    assert run.trajectory["x_m"].shape == (1500 * 15,)


def test_a_rigid_body_run_under_physical_energy_is_the_clis_bits(tmp_path):
    args = dict(uavs=3, steps=60, dynamics="rigid-body", field_mode="smooth", replicate=2)
    run = firetrack.simulate("train-2", "physical-balanced", **args)
    metrics, columns = cli_simulate(tmp_path, "--scenario", "train-2", "--gains", "physical-balanced", "--uavs", "3",
                                    "--steps", "60", "--dynamics", "rigid-body", "--field-mode", "smooth",
                                    "--replicate", "2")
    assert run.metrics["energy_model"] == "physical"
    assert without_clock(run.metrics) == without_clock(metrics)
    expect_same_trajectory(run.trajectory, columns)


def test_an_override_is_the_scenario_file_with_that_key_changed(tmp_path):
    source = os.path.join(os.environ["FIRETRACK_SOURCE_DIR"], "models", "scenarios", "test-2.yaml")
    text = open(source).read()
    assert "\ncontrol:" not in text  # the file keeps the default of control.boundary_points (5)
    changed = tmp_path / "test-2-three.yaml"
    changed.write_text(text + "control:\n  boundary_points: 3\n")
    by_file = firetrack.simulate(str(changed), "hand-tuned", uavs=6, steps=200)
    by_override = firetrack.simulate("test-2", "hand-tuned", uavs=6, steps=200,
                                     overrides={"control.boundary_points": 3})
    by_prefixed = firetrack.simulate("test-2", "hand-tuned", uavs=6, steps=200,
                                     overrides={"scenario.control.boundary_points": 3})
    shipped = firetrack.simulate("test-2", "hand-tuned", uavs=6, steps=200)
    for run in (by_override, by_prefixed):
        np.testing.assert_array_equal(run.trajectory["x_m"], by_file.trajectory["x_m"])
        assert run.metrics["coverage_mean"] == by_file.metrics["coverage_mean"]
    assert not np.array_equal(shipped.trajectory["x_m"], by_file.trajectory["x_m"])


def test_a_batch_gives_the_same_bits_on_one_thread_or_two_and_as_simulate():
    jobs = [dict(scenario=s, gains=g, uavs=5, steps=300, trajectory=True)
            for s in ("train-1", "test-3") for g in ("hand-tuned", "paper-balanced")]
    jobs.append(dict(scenario="test-1", gains="hand-tuned", uavs=3, steps=30, dynamics="rigid-body",
                     overrides={"airframe.body.mass_kg": 1.3}, trajectory=True))
    one = firetrack.run_batch(jobs, threads=1)
    two = firetrack.run_batch(jobs, threads=2)
    alone = [firetrack.simulate(**j) for j in jobs]
    for a, b, c in zip(one, two, alone):
        assert without_clock(a.metrics) == without_clock(b.metrics) == without_clock(c.metrics)
        for name in a.trajectory:
            np.testing.assert_array_equal(a.trajectory[name], b.trajectory[name])
            np.testing.assert_array_equal(a.trajectory[name], c.trajectory[name])
    heavier = firetrack.run_batch(jobs[-1:] + [dict(jobs[-1], overrides={"airframe.body.mass_kg": 1.6})])
    assert heavier[0].metrics["mean_power_w"] < heavier[1].metrics["mean_power_w"]  # more mass, more power


def test_bad_input_raises_input_error_naming_file_line_and_key(tmp_path):
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate("no-such-scenario", "hand-tuned")
    assert "no-such-scenario" in str(e.value)
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate("train-1", "hand-tuned", overrides={"control.no_such_key": 1.0})
    assert e.value.file == "overrides" and e.value.key == "control.no_such_key"
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate("train-1", "hand-tuned", overrides={"fleet.uav_count": 1e9})
    assert e.value.key == "fleet.uav_count"
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate("train-1", "hand-tuned", overrides={"airframe.body.dry_mass_kg": 1.3})
    assert "rigid-body" in e.value.message
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate("train-1", "hand-tuned", overrides={"control.field_mode": True})
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate("train-1", "hand-tuned", dynamics="quantum")
    assert e.value.key == "dynamics"
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: broken\nsteps: 100\nfleet:\n  uav_count: [1, 2\n")
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate(str(broken), "hand-tuned")
    assert e.value.file.endswith("broken.yaml") and e.value.line >= 4
    unknown = tmp_path / "unknown.yaml"
    unknown.write_text(open(os.path.join(os.environ["FIRETRACK_SOURCE_DIR"], "models", "scenarios", "test-1.yaml")).read()
                       + "no_such_key: 3\n")
    with pytest.raises(firetrack.InputError) as e:
        firetrack.simulate(str(unknown), "hand-tuned")
    assert e.value.key == "no_such_key" and e.value.line > 1
    with pytest.raises(firetrack.InputError) as e:
        firetrack.run_batch([dict(scenario="train-1", gains="hand-tuned"), dict(scenario="train-1", gains="hand-tuned", uavz=3)])
    assert e.value.key == "uavz" and "run 1" in str(e.value)
    with pytest.raises(TypeError):
        firetrack.simulate("train-1", "hand-tuned", uavs="fifteen")


def test_progress_is_reported_and_a_callbacks_error_stops_the_run():
    seen = []
    firetrack.simulate("train-1", "hand-tuned", uavs=3, steps=40, dynamics="rigid-body",
                       progress=lambda step, steps: seen.append((step, steps)))
    assert seen and seen[-1] == (40, 40) and all(s == 40 for _, s in seen)
    done = []
    firetrack.run_batch([dict(scenario="test-1", gains="hand-tuned", uavs=4, steps=100)] * 3, threads=2,
                        progress=lambda d, t: done.append((d, t)))
    assert done[-1] == (3, 3)

    def fail(step, steps):
        raise ZeroDivisionError("from the callback")
    with pytest.raises(ZeroDivisionError):
        firetrack.simulate("train-1", "hand-tuned", uavs=3, steps=400, dynamics="rigid-body", progress=fail)


def test_ctrl_c_stops_a_batch_cleanly():
    jobs = [dict(scenario="train-1", gains="hand-tuned", uavs=15, steps=2000, dynamics="rigid-body")] * 8
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        firetrack.run_batch(jobs, threads=2)
    took = time.monotonic() - start
    timer.join()
    assert took < 10.0, f"the batch took {took:.1f} s to stop"  # the whole batch takes minutes
    # The module still works after it.
    assert firetrack.simulate("test-1", "hand-tuned", uavs=2, steps=20).metrics["steps"] == 20


def test_a_dataframe_shares_the_columns():
    import pandas  # scripts/setup.sh installs python3-pandas: its absence fails
    run = firetrack.simulate("test-1", "hand-tuned", uavs=4, steps=50)
    frame = run.dataframe
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 200
    np.testing.assert_array_equal(frame["z_m"].to_numpy(), run.trajectory["z_m"])


def test_shipped_names_list_the_embedded_models():
    assert "train-1" in firetrack.shipped("scenarios")
    assert "hand-tuned" in firetrack.shipped("gains")
    assert "paper-quad" in firetrack.shipped("airframes")
    with pytest.raises(firetrack.InputError):
        firetrack.shipped("planets")


def test_evaluate_on_an_experiment_is_the_clis_evaluation_csv(tmp_path):
    out = tmp_path / "eval"
    import subprocess
    from conftest import binary
    subprocess.run([binary(), "evaluate", "--gains", "paper-balanced", "--experiment", "paper", "--uavs", "5",
                    "--steps", "200", "--threads", "2", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    import csv
    with open(out / "evaluation.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    runs = firetrack.evaluate("paper-balanced", experiment="paper", uavs=5, steps=200, threads=2)
    assert [r.metrics["scenario"] for r in runs] == [row["scenario"] for row in rows]
    assert [r.set for r in runs] == [row["set"] for row in rows] and {"train", "test"} <= {r.set for r in runs}
    for run, row in zip(runs, rows):
        assert run.metrics["coverage_final"] == float(row["coverage_final"])
        assert run.metrics["energy_remaining"] == float(row["energy_remaining"])
    with pytest.raises(firetrack.InputError):
        firetrack.evaluate("paper-balanced")


def test_model_text_is_the_shipped_file():
    path = os.path.join(os.environ["FIRETRACK_SOURCE_DIR"], "models", "gains", "hand-tuned.yaml")
    assert firetrack.model_text("gains", "hand-tuned") == open(path).read()
    assert firetrack.model_text("gains", path) == open(path).read()
    with pytest.raises(firetrack.InputError):
        firetrack.model_text("gains", "no-such-gains")
