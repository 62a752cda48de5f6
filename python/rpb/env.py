"""One rpb world as an MO-Gymnasium environment.

``WorldEnv`` wraps a world of the C++ library (``rpb._rpb.World``) in the Gymnasium API with
MO-Gymnasium's vector reward: ``reset(seed=None, options=None) -> (obs, info)``,
``step(action) -> (obs, reward, terminated, truncated, info)`` with ``reward`` a float64 NumPy
vector in objective order, ``observation_space`` (``Discrete`` of the world's state count),
``action_space`` (``Discrete(4)``: east, west, north, south), ``reward_space`` (a ``Box`` from the
world's per-action reward bounds), ``reward_dim``, ``render()`` (an OSMesa frame, height x width
x 3 uint8, with ``render_mode="rgb_array"``), ``pareto_front(gamma)`` (the exact Pareto front)
and ``convex_coverage_set(gamma)``, both by planning over the world's own rules.

Seeding follows Gymnasium: ``reset(seed=s)`` restarts the world's run from seed ``s`` (its
generator, layout and start); ``reset()`` begins the next episode of the same run, continuing its
stream; the first reset without a seed draws one from the environment's ``np_random``. The
same seed and the same actions give the same trajectory, on either backend.
"""

from __future__ import annotations

import os

import numpy as np

from . import _rpb
from . import spaces

try:
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - exercised by the no-Gymnasium test
    _gymnasium = None

__all__ = ["WorldEnv", "world_args", "world_args_and_seed", "RENDER_MODES"]

#: The render modes an environment supports.
RENDER_MODES = ("rgb_array",)

_SEED_LIMIT = 2**64


def option_of(keyword: str) -> str:
    """The command-line option a keyword stands for: ``ticks_per_action`` is ``--ticks-per-action``."""
    return "--" + keyword.replace("_", "-")


def world_args(world: str | None = None, scenario=None, **options) -> _rpb.WorldArgs:
    """The C++ world arguments (see ``world_args_and_seed``, whose seed this drops)."""
    return world_args_and_seed(world, scenario, **options)[0]


def world_args_and_seed(world: str | None = None, scenario=None, **options):
    """The C++ world arguments for ``world`` and the command line's world options, by name, and
    the scenario file's seed (None without a file or a seed in it).

    Every option of ``rpb simulate``'s world options is a keyword, with ``-`` written ``_``:
    ``backend``, ``map``, ``nonstationary``, ``relocate_every``, ``relocate_fraction``,
    ``random_layout``, ``fixed_start``, ``state``, ``ticks_per_action``, and the dynamics:
    ``dynamics`` ("servo" or "force"), ``action_seconds``, ``mass``, ``thrust``, ``friction``,
    ``restitution``, ``direction_noise``, ``magnitude_noise``, ``still_speed``, ``current``,
    ``velocity_state``, ``debris`` and ``pursuit`` ("on" or "off", or True or False) and ``drift``
    (a list of "PARAMETER=LOW:HIGH,every=N"). ``scenario`` is a scenario file (docs/scenarios.md,
    "Scenario files"): its values first, then ``world`` and every option given here over them, as
    the command line's options override the file.
    """
    args, seed = _rpb.read_scenario(os.fspath(scenario)) if scenario is not None else (_rpb.WorldArgs(), None)
    if world is not None:
        args.world = world
    for key, value in options.items():
        if key in ("world", "scenario", "scenario_record") or not hasattr(args, key):
            raise TypeError(f"unknown world option '{key}'")
        if value is None:
            continue
        current = getattr(args, key)
        if isinstance(current, str):
            value = ("on" if value else "off") if isinstance(value, bool) else os.fspath(value) if key == "map" else value
        try:
            setattr(args, key, value)
        except TypeError:
            raise TypeError(f"world option '{key}' takes {type(current).__name__}, got {value!r}") from None
    # A force-only setting under servo is refused, as the command line refuses it.
    given = [option_of(key) for key, value in options.items() if value is not None]
    _rpb.check_world_args(args, given, os.fspath(scenario) if scenario is not None else None)
    return args, seed


class _FallbackEnv:
    """The parts of ``gymnasium.Env`` the environments use, where Gymnasium is absent."""

    metadata: dict = {}
    render_mode = None
    spec = None
    _np_random = None

    @property
    def unwrapped(self):
        return self

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random = np.random.default_rng(seed)

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


_Base = _gymnasium.Env if _gymnasium is not None else _FallbackEnv


def _check_seed(seed):
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) < _SEED_LIMIT:
        raise ValueError(f"seed must be a whole number from 0 to 2^64 - 1, got {seed!r}")
    return int(seed)


class WorldEnv(_Base):
    """A registered rpb world with MO-Gymnasium's API (see the module's docstring)."""

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 4}

    def __init__(self, world: str | None = None, render_mode: str | None = None, width: int = 640, height: int = 480,
                 **options):
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ValueError(f"unknown render mode '{render_mode}' (expected {' or '.join(RENDER_MODES)})")
        args, self._scenario_seed = world_args_and_seed(world, **options)
        # A scenario's seed seeds the first reset that gives none (docs/python.md).
        self._world = _rpb.World(args)
        self.render_mode = render_mode
        self._size = (int(width), int(height))
        w = self._world
        self.observation_space = spaces.Discrete(w.state_count)
        self.action_space = spaces.Discrete(w.action_count)
        self.reward_space = spaces.Box(w.reward_min, w.reward_max, dtype=np.float64)
        self.reward_dim = len(w.objectives)
        self._seeded = False
        # The step is the C++ world's own: nothing in Python runs per step.
        self.step = w.step

    # Gymnasium's reset.
    def reset(self, *, seed=None, options=None):
        """Begins an episode: restarts the run from ``seed`` when given; returns (obs, info)."""
        seed = _check_seed(seed)
        if options:
            raise ValueError(f"reset takes no options, got {sorted(options)}")
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = self._scenario_seed if self._scenario_seed is not None else int(self.np_random.integers(0, 2**63))
        self._seeded = True
        obs = self._world.reset(seed)
        return obs, {"events": self._world.events}

    def step(self, action):  # noqa: F811 - replaced per instance by the C++ step (see __init__)
        """Takes one action; returns (obs, reward, terminated, truncated, info)."""
        return self._world.step(action)

    def render(self):
        """The current scene as an RGB frame (height x width x 3 uint8), or None without render_mode."""
        if self.render_mode is None:
            return None
        return self._world.render(*self._size)

    def close(self):
        """Releases the renderer; the environment may still be reset and stepped."""
        self._world.close()
        super().close()

    def pareto_front(self, gamma: float = 1.0) -> list[np.ndarray]:
        """The exact Pareto front of the layout in force, with discount ``gamma``.

        One value vector per point (objective order), ordered by increasing first objective: the
        expected discounted returns, from the start, of the deterministic policies that no other
        dominates, found by exact planning over the world's own rules (MO-Gymnasium's worlds
        hard-code theirs). Raises ``ValueError`` where the front is beyond the planner's budget;
        ``convex_coverage_set`` is then still within reach.
        """
        return list(self._world.pareto_front(float(gamma)))

    def convex_coverage_set(self, gamma: float = 1.0) -> list[np.ndarray]:
        """The exact convex coverage set: the points of the front optimal for some linear preference.

        Ordered by increasing weight of the first objective; the set ``rpb pareto`` prints.
        """
        return list(self._world.convex_coverage_set(float(gamma)))

    @property
    def objectives(self) -> list[str]:
        """The objectives' names, in reward order."""
        return list(self._world.objectives)

    @property
    def world(self) -> _rpb.World:
        """The C++ world (its spec: name, version, state_count, step_limit, bounds, backend)."""
        return self._world

    def __repr__(self):
        return f"<WorldEnv {self._world.name} ({self._world.backend})>"
