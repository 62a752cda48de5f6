"""The learners of the paper's protocol, from Python.

``rpb.run(world=..., algo="rpb", runs=..., episodes_per_pref=..., config="paper"|"tuned",
backend=..., jobs=..., seed=...)`` runs a run set exactly as ``rpb run`` does (the same argument
checks and messages, the same protocol, the same seeds: run i uses derive_seed(seed, i), and the
results do not depend on ``jobs``) and returns a ``RunSet``: its episodes (the columns of
``episodes.csv``), its summary (the figures of ``summary.json`` as NumPy arrays) and each run's
coverage set. ``rpb.load_coverage_set(path)`` reads a ``.rpbcs`` file; ``CoverageSet.policy(w)``
acts with the stored policy chosen for preference ``w``. ``rpb.plan(world, w, gamma)`` plans
exactly for one preference. ``rpb.experiment(name, out=..., world=..., backend=..., scale=...)``
runs an experiment into a folder, as ``rpb experiment`` does, and ``rpb.merge(out, shards)``
combines shard folders.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from . import _rpb
from .env import option_of, world_args, world_args_and_seed

try:
    import pandas as _pandas
except ImportError:  # pragma: no cover - pandas is optional
    _pandas = None

__all__ = ["run", "experiment", "merge", "RunSet", "CoverageSet", "load_coverage_set", "save_coverage_set", "plan", "Plan"]

CoverageSet = _rpb.CoverageSet

# The keywords of rpb.run that choose the world (the rest are the run set's).
_WORLD_KEYS = (frozenset(k for k in dir(_rpb.WorldArgs()) if not k.startswith("_")) - {"world", "scenario_record"}) | {
    "scenario"}
_RUN_KEYS = frozenset(k for k in dir(_rpb.RunArgs()) if not k.startswith("_")) - {"world", "no_quality"}


@dataclass
class RunSet:
    """What a run set produced."""

    #: One entry per learning episode, the columns of ``rpb run``'s episodes.csv: run, pref_index,
    #: episode, steps, terminated, scalarized, w_<objective>..., <objective>... (NumPy arrays).
    episode_arrays: dict
    #: The figures over runs: per preference gamma_c, gamma_l (and greedy_end, greedy_start), per
    #: change loss (and greedy_loss), each a dict of ``runs`` (runs x entries), ``mean`` and ``sd``;
    #: mean_loss and bootstraps as (mean, sd); preferences, seeds, coverage_quality.
    summary: dict
    #: Each run's coverage set (RPB's steppingstones, or SQ-L's final policy).
    coverage_sets: list

    @property
    def episodes(self):
        """The episodes as a pandas DataFrame where pandas is importable, else the dict of arrays."""
        if _pandas is None:
            return self.episode_arrays
        return _pandas.DataFrame(self.episode_arrays)


def run(world: str | None = None, *, quality: bool = True, **options) -> RunSet:
    """Runs a run set of the protocol; keywords are ``rpb run``'s options with ``-`` as ``_``.

    World options: backend, map, nonstationary, relocate_every, relocate_fraction, random_layout,
    fixed_start, state, ticks_per_action, the dynamics (as ``rpb.make``) and ``scenario`` (a scenario
    file, whose seed is the run's unless ``seed`` is given). Run options: algo, config, init, runs,
    episodes_per_pref, prefs, phi, distance, robustness, window, eval_episodes, alpha, epsilon,
    gamma, seed, jobs (default: all cores), execution, tlo_thresholds, rfpb_regions,
    rfpb_membership, ols_weight_floor, max_offline_episodes; ``quality=False`` is --no-quality.
    A bad option raises ValueError with the command line's message; Ctrl-C stops the run set at
    the end of each run's current block and raises KeyboardInterrupt.
    """
    args = _rpb.RunArgs()
    world_options = {k: v for k, v in options.items() if k in _WORLD_KEYS}
    args.world, seed = world_args_and_seed(world, **world_options)
    if options.get("seed") is None and seed is not None:
        options = {**options, "seed": seed}
    for key, value in options.items():
        if key in _WORLD_KEYS:
            continue
        if key not in _RUN_KEYS:
            raise TypeError(f"unknown run option '{key}'")
        if value is not None:
            setattr(args, key, str(value) if isinstance(value, os.PathLike) else value)
    args.no_quality = not quality
    out = _rpb.run(args)
    return RunSet(episode_arrays=out["episodes"], summary=out["summary"], coverage_sets=list(out["coverage_sets"]))


# experiment()'s keywords: `rpb experiment`'s options (option_of).
_EXPERIMENT_KEYS = {"config", "world", "backend", "scale", "jobs", "seed", "shard", "phase", "sweeps",
                    "ticks_per_action", "runs", "episodes_per_pref", "scenario"}


def experiment(name: str, *, out, progress: bool = False, **options) -> str:
    """Runs one of the paper's experiments into the folder ``out``, exactly as ``rpb experiment NAME
    --out OUT`` does: the same plan, checks, messages, resume, lock and shards, and the same files,
    byte for byte. Keywords are the command's options with ``-`` as ``_``: config, world, backend,
    scale, jobs (default: all cores), seed, shard ("K/N"), phase, sweeps, ticks_per_action, runs,
    episodes_per_pref (physical only) and scenario (a file whose values apply where no keyword
    gives one). ``progress=True`` prints the command's progress lines on stderr. Returns the line
    that says what was written; a bad option raises ValueError with the command line's message.
    """
    request = _rpb.ExperimentRequest()
    request.name = name
    request.out = os.fspath(out)
    given = []
    for key, value in options.items():
        if key not in _EXPERIMENT_KEYS:
            raise TypeError(f"unknown experiment option '{key}'")
        if value is None:
            continue
        setattr(request, key, os.fspath(value) if isinstance(value, os.PathLike) else value)
        given.append(option_of(key))
    return _rpb.experiment(request, given, progress)


def merge(out, shards) -> str:
    """Combines the shard folders of an experiment into ``out``, exactly as ``rpb merge`` does."""
    return _rpb.merge(os.fspath(out), [os.fspath(s) for s in shards])


def load_coverage_set(path) -> CoverageSet:
    """Reads a coverage-set file (.rpbcs, as ``rpb run`` writes); ValueError for a bad file."""
    return _rpb.read_coverage_set(os.fspath(path))


def save_coverage_set(coverage_set: CoverageSet, path) -> None:
    """Writes a coverage set as a .rpbcs file that ``rpb render --policy`` and load_coverage_set read."""
    with open(os.fspath(path), "wb") as f:
        f.write(coverage_set.to_bytes())


@dataclass(frozen=True)
class Plan:
    """What exact planning found for one preference, from the start state."""

    scalarized: float  #: the optimal expected discounted scalarized return
    value: np.ndarray  #: the optimal policy's expected discounted return per objective


def plan(world: str | None, weights, gamma: float | None = None, **options) -> Plan:
    """Plans optimally for preference ``weights`` with discount ``gamma`` (default: the world's).

    ``options`` choose the layout (``map=``, as ``rpb.make``); planning is over the grid model.
    """
    args = world_args(world, **options)
    if gamma is None:
        gamma = _rpb.default_gamma(args.world)
    scalarized, value = _rpb.plan(args, [float(x) for x in np.asarray(weights, dtype=np.float64).ravel()], float(gamma))
    return Plan(scalarized=scalarized, value=value)
