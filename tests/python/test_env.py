"""firetrack.Env and VectorEnv: the potential field's own commands reproduce simulate bit for
bit (the oracle), the seed controls every draw, random actions keep the episode physical, and
bad actions raise instead of crashing the interpreter."""
import numpy as np
import pytest

import firetrack
from conftest import without_clock


def fly_field(env, gains, seed=None):
    obs, info = env.reset(seed=seed)
    rewards, steps = [], 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.field_action(gains))
        rewards.append(reward)
        steps += 1
        if terminated or truncated:
            return steps, rewards, info


@pytest.mark.parametrize("dynamics,uavs,steps,field_mode", [("kinematic", 15, 6000, None),
                                                            ("kinematic", 6, 500, "smooth"),
                                                            ("rigid-body", 3, 50, None)])
def test_the_fields_own_setpoints_reproduce_simulate_bit_for_bit(dynamics, uavs, steps, field_mode):
    run = firetrack.simulate("train-1", "hand-tuned", uavs=uavs, steps=steps, dynamics=dynamics,
                             field_mode=field_mode)
    env = firetrack.Env("train-1", uavs=uavs, steps=steps, dynamics=dynamics, field_mode=field_mode,
                        gains="hand-tuned", record_trajectory=True)
    flown, rewards, _ = fly_field(env, "hand-tuned")
    assert flown == steps
    metrics = env.metrics()
    assert without_clock(metrics) == without_clock(run.metrics)
    trajectory = env.trajectory()
    for name, column in run.trajectory.items():
        np.testing.assert_array_equal(trajectory[name], column, err_msg=name)
    # The reward with no energy or crash weight is FC(k); its mean is coverage_mean.
    assert abs(np.mean(rewards) - run.metrics["coverage_mean"]) < 1e-12
    assert rewards[-1] == run.metrics["coverage_final"]


def test_the_seed_controls_the_launch_and_seed_s_is_simulates_replicate_s():
    env = firetrack.Env("test-3", uavs=5, steps=30, gains="hand-tuned", record_trajectory=True)
    first, _ = env.reset(seed=4)
    again, _ = env.reset(seed=4)
    other, _ = env.reset(seed=5)
    nominal, _ = env.reset(seed=0)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first[:, 0:2], other[:, 0:2])
    layout = env.observation_layout
    # Launch jitter is Normal(0, 1 m) per axis: a replicate moves every UAV by some metres at most.
    shift = first[:, layout["position"]] - nominal[:, layout["position"]]
    assert 0.0 < np.abs(shift[:, :2]).max() < 6.0 and np.all(shift[:, 2] == 0.0)
    env.reset(seed=4)
    while True:
        *_, terminated, truncated, _ = env.step(env.field_action())
        if terminated or truncated:
            break
    run = firetrack.simulate("test-3", "hand-tuned", uavs=5, steps=30, replicate=4)
    np.testing.assert_array_equal(env.trajectory()["y_m"], run.trajectory["y_m"])
    # seed=None: the next replicate (0 on a fresh environment).
    fresh = firetrack.Env("test-3", uavs=5, steps=30)
    obs0, info0 = fresh.reset()
    obs1, info1 = fresh.reset()
    assert info0["replicate"] == 0 and info1["replicate"] == 1
    np.testing.assert_array_equal(obs0, nominal)


def test_random_actions_keep_the_episode_physical():
    env = firetrack.Env("train-2", uavs=6, steps=200, energy_weight=1.0)
    rng = np.random.default_rng(11)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.shape == obs.shape and env.action_space.shape == (6, 3)
    vmax = env.limits["max_speed_mps"]
    layout = env.observation_layout
    while True:
        action = env.action_space.sample(rng) if isinstance(env.action_space, firetrack.Box) else env.action_space.sample()
        obs, reward, terminated, truncated, info = env.step(action * 3.0)  # beyond the box: saturated
        assert np.all(np.isfinite(obs))
        speed = np.hypot(obs[:, 3], obs[:, 4])
        assert np.all(speed <= vmax * (1 + 1e-12))
        assert 0.0 <= info["coverage"] <= 1.0
        assert info["energy_spent_j"] > 0.0
        assert reward <= info["coverage"]  # the energy term only subtracts
        assert np.all((obs[:, layout["energy"]] >= 0.0) & (obs[:, layout["energy"]] <= 1.0))
        if terminated or truncated:
            break
    assert truncated and info["step"] == 200


def test_bad_actions_and_a_closed_environment_raise():
    env = firetrack.Env("test-1", uavs=4, steps=10, gains="hand-tuned")
    with pytest.raises(RuntimeError):
        env.step(np.zeros((4, 3)))  # before reset
    env.reset(seed=0)
    with pytest.raises(firetrack.InputError) as e:
        env.step(np.zeros((3, 3)))
    assert "(4, 3)" in str(e.value)
    bad = np.zeros((4, 3))
    bad[2, 1] = np.nan
    with pytest.raises(firetrack.InputError) as e:
        env.step(bad)
    assert "UAV 2" in str(e.value)
    with pytest.raises(firetrack.InputError):
        env.step("fast")
    with pytest.raises(firetrack.InputError):
        env.reset(seed=-1)
    with pytest.raises(firetrack.InputError):
        env.field_action(42)
    for _ in range(10):
        env.step(np.zeros((4, 3)))
    with pytest.raises(RuntimeError):
        env.step(np.zeros((4, 3)))  # the episode ended
    env.close()
    assert env.closed
    with pytest.raises(RuntimeError):
        env.reset(seed=0)
    with pytest.raises(firetrack.InputError):
        firetrack.Env("test-1", neighbours=-1)


def test_a_vector_of_environments_is_the_single_ones_on_any_thread_count():
    kwargs = dict(uavs=4, steps=15, gains="hand-tuned")
    runs = {}
    for threads in (1, 2):
        venv = firetrack.VectorEnv("test-2", 3, threads=threads, **kwargs)
        obs, _ = venv.reset(seed=7)
        trace = [obs.copy()]
        for _ in range(16):
            obs, rewards, terminated, truncated, _ = venv.step(venv.field_actions())
            trace.append(obs.copy())
        runs[threads] = np.array(trace)
        venv.close()
    np.testing.assert_array_equal(runs[1], runs[2])
    # Environment k's first episode is Env's with seed 7 + k.
    single = firetrack.Env("test-2", **kwargs)
    for k in range(3):
        obs, _ = single.reset(seed=7 + k)
        np.testing.assert_array_equal(runs[1][0, k], obs)
        for step in range(15):
            obs, *_ = single.step(single.field_action())
            np.testing.assert_array_equal(runs[1][step + 1, k], obs)
