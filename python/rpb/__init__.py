"""rpb: multi-objective reinforcement learning in non-stationary physical worlds (docs/python.md).

- ``rpb.make(world, backend=..., map=..., nonstationary=..., render_mode=...)``: one world with
  MO-Gymnasium's API (``rpb.env.WorldEnv``);
- ``rpb.vector.make(world, num_envs, backend=..., num_threads=..., seed=...)``: many worlds
  stepped by C++ threads (``rpb.vector.VectorEnv``);
- ``rpb.run(...)``, ``rpb.experiment(name, out=...)``, ``rpb.load_coverage_set(path)``, ``rpb.plan(world, weights, gamma)``: the
  learners, their coverage sets and exact planning (``rpb.learn``);
- ``rpb.worlds()``: the registered worlds.

Where Gymnasium is importable the environments are ``gymnasium.Env`` subclasses on Gymnasium's
spaces, and every world is registered as ``rpb/<world>-v<version>`` (``gymnasium.make``, and
``gymnasium.make_vec`` with ``vectorization_mode="vector_entry_point"``).
"""

from __future__ import annotations

import copy as _copy

from . import _rpb
from . import spaces, vector
from .env import WorldEnv
from .learn import CoverageSet, Plan, RunSet, experiment, load_coverage_set, merge, plan, run, save_coverage_set

__version__ = _rpb.__version__

__all__ = [
    "make", "worlds", "env_id", "WorldEnv", "vector", "spaces", "run", "RunSet", "CoverageSet",
    "load_coverage_set", "save_coverage_set", "plan", "Plan", "experiment", "merge", "__version__",
]


def worlds() -> list[dict]:
    """The registered worlds, in the order ``rpb worlds`` lists them: name, version, objectives,
    title and default_gamma of each."""
    return [_rpb.world_info(name) for name in _rpb.world_names()]


def env_id(world: str) -> str:
    """The Gymnasium id under which ``world`` is registered: ``rpb/<world>-v<version>``."""
    return f"rpb/{world}-v{_rpb.world_info(world)['version']}"


class EnvSpec:
    """What made an environment (Gymnasium's ``EnvSpec`` where Gymnasium is absent)."""

    def __init__(self, id, kwargs):
        self.id = id
        self.entry_point = "rpb.env:WorldEnv"
        self.kwargs = dict(kwargs)
        self.max_episode_steps = None
        self.nondeterministic = False

    def make(self, **kwargs):
        return make(**{**self.kwargs, **kwargs})

    def __repr__(self):
        return f"EnvSpec(id={self.id!r}, kwargs={self.kwargs!r})"


def make(world: str, **options) -> WorldEnv:
    """One world with MO-Gymnasium's API; ``options`` are the command line's world options
    (backend, map, nonstationary, relocate_every, relocate_fraction, random_layout, fixed_start,
    state, ticks_per_action, the dynamics and their settings, scenario: see ``env.world_args``)
    and render_mode, width, height. Raises ValueError with the command line's message for a bad
    world, backend, map, scenario or option."""
    env = WorldEnv(world, **options)
    kwargs = {"world": env.world.name, **options}
    if _gymnasium is not None:
        spec = _copy.deepcopy(_gymnasium.spec(env_id(env.world.name)))
        spec.kwargs = kwargs
        env.spec = spec
    else:
        env.spec = EnvSpec(env_id(env.world.name), kwargs)
    return env


try:
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - exercised by the no-Gymnasium test
    _gymnasium = None

if _gymnasium is not None:
    for _name in _rpb.world_names():
        if env_id(_name) not in _gymnasium.registry:
            _gymnasium.register(id=env_id(_name), entry_point="rpb.env:WorldEnv", kwargs={"world": _name},
                                vector_entry_point="rpb.vector:VectorEnv", nondeterministic=False,
                                disable_env_checker=False)
