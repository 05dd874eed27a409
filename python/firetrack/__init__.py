"""firetrack from Python: runs, batches, studies and a multi-UAV fire-tracking environment.

The functions here call the C++ functions the ``firetrack`` command line calls (docs/python.md):

    import firetrack
    run = firetrack.simulate("train-1", "hand-tuned", uavs=15, steps=6000)
    run.metrics["coverage_final"]          # metrics.json's keys and values
    run.trajectory["x_m"]                  # trajectory.csv's columns as numpy arrays

    env = firetrack.Env("train-1", uavs=15, steps=6000, gains="hand-tuned")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.field_action())

Bad input raises firetrack.InputError (a ValueError with .file, .line, .key); a run that cannot
complete raises firetrack.RunError.
"""

import json as _json
import sys as _sys

import numpy as _np

from . import _firetrack as _core
from ._firetrack import InputError, RunError

__all__ = ["InputError", "RunError", "Run", "simulate", "run_batch", "evaluate", "shipped", "model_text", "Study",
           "Box", "Env", "VectorEnv"]

_KINDS = ("scenarios", "gains", "airframes", "experiments", "studies")


def shipped(kind):
    """The names of the models embedded in firetrack: kind is one of scenarios, gains,
    airframes, experiments, studies."""
    if kind not in _KINDS:
        raise InputError(f"kind: expected one of {', '.join(_KINDS)}, got {kind!r}")
    return list(_core._shipped(kind))


def model_text(kind, name):
    """The YAML text of a shipped model (``model_text("scenarios", "train-1")``) or of a file:
    a start for a file of one's own (docs/configuration.md gives every key)."""
    if kind not in _KINDS:
        raise InputError(f"kind: expected one of {', '.join(_KINDS)}, got {kind!r}")
    return _core._model_text(kind, name)


class Run:
    """One run's result: ``metrics`` (metrics.json as a dict), ``trajectory`` (trajectory.csv's
    column names -> read-only numpy arrays, one row per UAV per step, step-major: step and uav
    int32, the rest float64, views into the run's rows but t_s and tilt_deg; None when not
    kept), ``metrics_json`` (the text simulate writes) and ``failure`` (None, or why a batch's
    run stopped)."""

    __slots__ = ("metrics", "metrics_json", "trajectory", "failure", "set")

    def __init__(self, raw):
        self.metrics_json = raw["metrics_json"]
        self.metrics = _json.loads(self.metrics_json)
        self.trajectory = raw["trajectory"]
        self.failure = raw["failure"] or None
        self.set = raw.get("set")  # evaluate: the experiment's set ("train", "test"), else None

    @property
    def dataframe(self):
        """The trajectory as a pandas DataFrame (needs pandas)."""
        if self.trajectory is None:
            raise ValueError("this run kept no trajectory (trajectory=False)")
        import pandas
        return pandas.DataFrame(self.trajectory, copy=False)

    def __repr__(self):
        m = self.metrics
        if self.failure:
            return f"<firetrack.Run failed: {self.failure}>"
        return (f"<firetrack.Run {m.get('scenario')} {m.get('uav_count')} UAVs {m.get('steps')} steps "
                f"{m.get('dynamics')}: coverage_final {m.get('coverage_final')}, "
                f"energy_remaining {m.get('energy_remaining')}>")


def simulate(scenario, gains, *, uavs=0, steps=0, dynamics="kinematic", energy=None, airframe=None,
             physics_hz=None, field_mode=None, replicate=0, overrides=None, trajectory=True, progress=None):
    """One run, as ``firetrack simulate`` flies it, without writing files.

    scenario, gains, airframe: a shipped name (``shipped("scenarios")``) or a YAML path.
    uavs, steps: 0 keeps the scenario's. dynamics: "kinematic" or "rigid-body"; energy:
    "idealised" or "physical" (None: physical for rigid body); field_mode: "paper" or "smooth"
    (None: the scenario's). replicate > 0 jitters the launch (and seeds the turbulence).
    overrides: {parameter path: value}, e.g. {"control.boundary_points": 5,
    "airframe.body.dry_mass_kg": 1.3, "gains.c3": 0.5}. progress(step, steps) is called now
    and then. Ctrl-C stops the run (KeyboardInterrupt)."""
    raw = _core._simulate(scenario, gains, uavs=uavs, steps=steps, dynamics=dynamics, energy=energy,
                          airframe=airframe, physics_hz=physics_hz, field_mode=field_mode, replicate=replicate,
                          overrides=overrides, trajectory=trajectory, progress=progress)
    run = Run(raw)
    if run.failure:
        raise RunError(run.failure)
    return run


def run_batch(jobs, *, threads=0, progress=None, errors="raise"):
    """Runs a list of jobs, each a dict of simulate's keyword arguments (scenario and gains
    required; trajectory defaults to False here), on ``threads`` threads (0: one per core) with
    the GIL released. Results come back in the jobs' order, each the bits ``simulate`` (and
    the command line) gives, whatever the thread count. progress(done, total) is called as
    runs finish. errors="raise" raises RunError for the first run that failed; "keep" returns
    it with .failure set. Ctrl-C stops the batch (KeyboardInterrupt)."""
    if errors not in ("raise", "keep"):
        raise InputError(f"errors: expected 'raise' or 'keep', got {errors!r}")
    raws = _core._run_batch([dict(j) for j in jobs], threads=threads, progress=progress)
    runs = [Run(r) for r in raws]
    if errors == "raise":
        for i, run in enumerate(runs):
            if run.failure:
                raise RunError(f"run {i}: {run.failure}")
    return runs


class Study(_core._Study):
    """A sensitivity study (docs/sensitivity.md) from Python: a shipped name or a YAML file, with
    the sizes ``firetrack sensitivity`` can override (0: the file's).

    ``problem`` is SALib's problem dictionary (problem.json: names, bounds, dists, and the
    "salib" call recipe); ``X`` the study's own design (samples.csv's rows, physical units;
    OAT rows hold the base point's values); ``evaluate(X)`` the outputs (rows x outputs, the
    means over scenarios and replicates) of any rows, e.g. a SALib or pymoo sample of your own;
    ``analyze(Y)`` firetrack's Morris, Sobol or OAT indices of the design's outputs, as the
    study's report computes them; ``run(out)`` the whole study with its files, as the command
    line runs it."""

    def __init__(self, study, *, trajectories=0, base_samples=0, points=0, steps=0, replicates=0):
        super().__init__(study, trajectories=trajectories, base_samples=base_samples, points=points, steps=steps,
                         replicates=replicates)
        self.problem = _json.loads(self._problem_json())
        self.X = self._sample()

    def evaluate(self, X, *, threads=0, progress=None, return_std=False):
        """Y (rows x outputs) for the rows of X (one column per parameter, physical units); with
        return_std also the replicate standard deviations (NaN with one replicate). Integer
        parameters are rounded, NaN keeps the base point's value; a value outside its bounds
        raises InputError. Ctrl-C stops between blocks of rows."""
        y, y_std = self._evaluate(_np.asarray(X, dtype=_np.float64), threads=threads, progress=progress)
        return (y, y_std) if return_std else y

    def analyze(self, Y, Y_std=None):
        """{output: indices} of the design's outputs Y (rows of X x outputs): Morris mu, mu_star,
        sigma, mu_star_conf; Sobol S1, S1_conf, ST, ST_conf; OAT low, high, range; each with its
        noise_floor (from Y_std, the replicate noise; NaN without) and below_noise flags."""
        return self._analyze(_np.asarray(Y, dtype=_np.float64),
                             None if Y_std is None else _np.asarray(Y_std, dtype=_np.float64))

    def run(self, out, *, threads=0, resume=False, say=None):
        """Runs the whole study into directory ``out`` (the command line's files: samples.csv,
        results.csv, indices.csv, problem.json, report.md, figures); progress lines go to
        say(line), by default to stderr. Returns the files written. Ctrl-C stops the study
        after the block of points in progress, whose checkpoint is kept: resume=True continues
        it with the same bits."""
        if say is None:
            def say(line):
                print(line, file=_sys.stderr)
        return self._run(str(out), threads=threads, resume=resume, say=say)


def evaluate(gains, *, scenarios=None, experiment=None, uavs=0, steps=0, boundary_target=None,
             dynamics="kinematic", energy=None, airframe=None, physics_hz=None, overrides=None, threads=0,
             progress=None, errors="raise"):
    """``firetrack evaluate`` without its files: ``gains`` flown on each of ``scenarios`` (names
    or paths), or on an ``experiment``'s train and test scenarios (its fleet size and steps),
    on ``threads`` threads. Returns one Run per scenario, in order, each with ``.set`` ("train",
    "test", or "" for scenarios); overrides as simulate's, applied to every run."""
    if (scenarios is None) == (experiment is None):
        raise InputError("scenarios: give either scenarios or experiment")
    raws = _core._evaluate(gains, list(scenarios or []), experiment or "", uavs, steps, boundary_target or "",
                           dynamics, energy, airframe, physics_hz, overrides, threads, progress)
    runs = [Run(r) for r in raws]
    if errors == "raise":
        for run in runs:
            if run.failure:
                raise RunError(f"{run.metrics.get('scenario')}: {run.failure}")
    return runs


class Box:
    """A box of real numbers as Gymnasium's spaces.Box describes one: low, high, shape, dtype."""

    def __init__(self, low, high, shape, dtype=_np.float64):
        self.shape = tuple(shape)
        self.dtype = _np.dtype(dtype)
        self.low = _np.broadcast_to(_np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = _np.broadcast_to(_np.asarray(high, dtype=self.dtype), self.shape).copy()

    def sample(self, rng):
        """A uniform draw from the box (finite bounds) with numpy Generator ``rng``."""
        return rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = _np.asarray(x)
        return x.shape == self.shape and bool(_np.all(x >= self.low) and _np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


try:  # Gymnasium's own Box when gymnasium is importable (it is not a Debian package)
    import gymnasium as _gym
    from gymnasium import spaces as _spaces

    def _box(low, high, shape):
        return _spaces.Box(low=low, high=high, shape=shape, dtype=_np.float64)
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None

    def _box(low, high, shape):
        return Box(low, high, shape)


def _spaces_of(limits, layout, n, k=None):
    vmax, climb = limits["max_speed_mps"], limits["max_climb_rate_mps"]
    lead = (n, 3) if k is None else (k, n, 3)
    high = _np.broadcast_to(_np.array([vmax, vmax, climb]), lead)
    action = _box(-high, high, lead)
    obs_shape = (n, layout["row_size"]) if k is None else (k, n, layout["row_size"])
    observation = _box(-_np.inf, _np.inf, obs_shape)
    return action, observation


class Env(_core._Env, _gym.Env if _gym is not None else object):
    """The co-simulation as a Gymnasium-style environment (docs/python.md, "The environment").

    A gymnasium.Env when gymnasium is importable (registered as firetrack/FireTrack-v0).
    One step is one high-level step (dt_s). The action is every UAV's velocity command, shape
    (uav_count, 3) in m/s, world frame; step() saturates it as the potential field's own
    setpoints are (horizontal speed, climb rate, altitude band, the AOI over one step; a
    crashed UAV's is ignored). action_space holds the per-axis bounds of that saturation.
    The observation is (uav_count, row_size), laid out as ``observation_layout`` says. The
    reward is the step's coverage FC(k) minus energy_weight x the fleet's energy spent in the
    step over its initial energy minus crash_penalty x the step's crashes over uav_count.
    terminated: every UAV crashed; truncated: the scenario's last step flown.

    reset(seed=s) flies replicate s: 0 the nominal launch (simulate's default), s > 0
    simulate's ``replicate=s`` (launch jitter, turbulence streams); seed=None takes the next
    replicate (0 on the first reset). ``field_action(gains)`` is the potential field's command
    for the current state: stepping with it reproduces simulate bit for bit."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None

    def __init__(self, scenario, *, gains=None, uavs=0, steps=0, dynamics="kinematic", energy=None, airframe=None,
                 physics_hz=None, field_mode=None, overrides=None, neighbours=4, energy_weight=0.0,
                 crash_penalty=0.0, record_trajectory=False):
        super().__init__(scenario, gains=gains, uavs=uavs, steps=steps, dynamics=dynamics, energy=energy,
                         airframe=airframe, physics_hz=physics_hz, field_mode=field_mode, overrides=overrides,
                         neighbours=neighbours, energy_weight=energy_weight, crash_penalty=crash_penalty,
                         record_trajectory=record_trajectory)
        self.limits = self._limits
        self.observation_layout = self._layout
        self.action_space, self.observation_space = _spaces_of(self.limits, self.observation_layout, self.num_uavs)

    @property
    def unwrapped(self):
        return self

    def metrics(self):
        """The episode's metrics.json dict (of the steps flown so far); wall_time_s is the time
        spent in step()."""
        return _json.loads(self._metrics_json())

    def render(self):
        return None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class VectorEnv(_core._VectorEnv):
    """num_envs environments of one scenario stepped together on ``threads`` threads with the
    GIL released. step(actions (num_envs, uav_count, 3)) returns (obs, rewards, terminated,
    truncated, info) in arrays it owns and overwrites at the next step (copy what you keep).
    An environment whose episode ended resets at the next step (Gymnasium's next-step
    autoreset: that step's action is ignored, its reward 0). reset(seed=s): environment k's
    episodes fly replicates s + k, s + k + num_envs, ...; results do not depend on threads."""

    metadata = {"render_modes": [], "autoreset_mode": "NextStep"}

    def __init__(self, scenario, num_envs, *, threads=0, gains=None, uavs=0, steps=0, dynamics="kinematic",
                 energy=None, airframe=None, physics_hz=None, field_mode=None, overrides=None, neighbours=4,
                 energy_weight=0.0, crash_penalty=0.0):
        super().__init__(scenario, num_envs, threads=threads, gains=gains, uavs=uavs, steps=steps, dynamics=dynamics,
                         energy=energy, airframe=airframe, physics_hz=physics_hz, field_mode=field_mode,
                         overrides=overrides, neighbours=neighbours, energy_weight=energy_weight,
                         crash_penalty=crash_penalty)
        self.observation_layout = self._layout
        self.limits = self._limits
        self.action_space, self.observation_space = _spaces_of(self.limits, self.observation_layout, self.num_uavs,
                                                               self.num_envs)

    def metrics(self, index):
        """Environment ``index``'s current episode's metrics.json dict."""
        return _json.loads(self._metrics_json(index))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


if _gym is not None:  # pragma: no cover - depends on the machine
    try:
        _gym.register(id="firetrack/FireTrack-v0", entry_point="firetrack:Env", kwargs={"scenario": "train-1"})
    except Exception:  # already registered (a reload)
        pass
