"""rpb.make: spaces and dtypes, seeding, terminated vs truncated, rewards equal to the C++ world's
(`rpb simulate`), the exact front of Deep Sea Treasure, errors with the command line's messages,
and the API without Gymnasium."""

import csv
import io
import os
import subprocess
import sys

import numpy as np
import pytest

import rpb
from conftest import world_names

WORLDS = world_names()
EAST, WEST, NORTH, SOUTH = 0, 1, 2, 3


@pytest.mark.parametrize("world", WORLDS)
def test_spaces_and_dtypes(world):
    env = rpb.make(world, backend="grid")
    info = {w["name"]: w for w in rpb.worlds()}[world]
    m = len(info["objectives"])
    assert env.reward_dim == m and env.objectives == info["objectives"]
    assert env.observation_space.n == env.world.state_count
    assert env.action_space.n == 4
    assert env.reward_space.shape == (m,) and env.reward_space.dtype == np.float64
    np.testing.assert_array_equal(env.reward_space.low, env.world.reward_min)
    np.testing.assert_array_equal(env.reward_space.high, env.world.reward_max)
    obs, info = env.reset(seed=1)
    assert isinstance(obs, int) and obs in env.observation_space and isinstance(info, dict)
    env.action_space.seed(2)
    for _ in range(300):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs in env.observation_space
        assert isinstance(reward, np.ndarray) and reward.dtype == np.float64 and reward.shape == (m,)
        assert reward in env.reward_space, reward
        assert type(terminated) is bool and type(truncated) is bool and isinstance(info, dict)
        if terminated or truncated:
            env.reset()
    assert env.unwrapped is env and env.spec.id == rpb.env_id(world)


def trajectory(env, seed, actions):
    out = [env.reset(seed=seed)[0]]
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        out.append((obs, tuple(reward), terminated, truncated))
        if terminated or truncated:
            out.append(env.reset()[0])
    return out


@pytest.mark.parametrize("backend", ["grid", "bullet"])
@pytest.mark.parametrize("world", WORLDS)
def test_the_same_seed_gives_the_same_trajectory(world, backend):
    actions = np.random.default_rng(5).integers(0, 4, size=400 if backend == "grid" else 150)
    a = rpb.make(world, backend=backend, nonstationary=True, relocate_every=2)
    b = rpb.make(world, backend=backend, nonstationary=True, relocate_every=2)
    assert trajectory(a, 11, actions) == trajectory(b, 11, actions)
    # reset(seed) reseeds: the same env replays its own trajectory.
    assert trajectory(a, 11, actions) == trajectory(b, 11, actions)
    # reset() without a seed continues the run: two seeded envs agree episode after episode.
    a.reset(seed=3), b.reset(seed=3)
    assert [a.reset()[0] for _ in range(5)] == [b.reset()[0] for _ in range(5)]


def test_a_first_reset_without_a_seed_draws_one_from_np_random():
    # sar draws its start per run, so unseeded environments start in different cells.
    starts = {rpb.make("sar", backend="grid").reset()[0] for _ in range(20)}
    assert len(starts) > 1
    # ... and reset(seed=s) after them is the same as in a fresh environment.
    env = rpb.make("sar", backend="grid")
    env.reset()
    assert env.reset(seed=4)[0] == rpb.make("sar", backend="grid").reset(seed=4)[0]


def test_terminated_and_truncated_are_told_apart():
    env = rpb.make("dst", backend="grid")
    env.reset(seed=0)
    obs, reward, terminated, truncated, _ = env.step(SOUTH)  # the first treasure lies below the start
    assert (terminated, truncated) == (True, False)
    np.testing.assert_array_equal(reward, [-1.0, 1.0])
    env.reset(seed=0)
    limit = env.world.step_limit
    for t in range(1, limit + 1):
        obs, reward, terminated, truncated, _ = env.step(WEST)  # against the wall: never a treasure
        assert not terminated
        assert truncated == (t == limit)
    with pytest.raises(ValueError, match="call reset"):
        env.step(WEST)


def simulate_csv(exe, world, backend, episodes, seed):
    out = subprocess.run([exe, "simulate", "--world", world, "--backend", backend, "--episodes", str(episodes),
                          "--seed", str(seed)], check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


@pytest.mark.parametrize("backend", ["grid", "bullet"])
@pytest.mark.parametrize("world", WORLDS)
def test_rewards_equal_rpb_simulate_for_the_same_seed(rpb_exe, world, backend):
    seed, episodes = 7, 6 if backend == "grid" else 2
    rows = simulate_csv(rpb_exe, world, backend, episodes, seed)
    env = rpb.make(world, backend=backend)
    policy = rpb._rpb.Rng(rpb._rpb.derive_seed(seed, 1))  # the stream rpb simulate's random policy uses
    for e, row in enumerate(rows):
        env.reset(seed=seed if e == 0 else None)
        total, steps = np.zeros(env.reward_dim), 0
        while True:
            _, reward, terminated, truncated, _ = env.step(policy.below(4))
            total += reward
            steps += 1
            if terminated or truncated:
                break
        assert steps == int(row["steps"]) and int(terminated) == int(row["terminated"]) and int(truncated) == int(row["truncated"])
        assert list(total) == [float(row[o]) for o in env.objectives], f"episode {e}"


# The published Deep Sea Treasure front (Vamplew et al. 2011), as tests/worlds/dst_test.cpp holds
# it: (treasure, steps of the shortest path to it).
DST_FRONT = [(1, 1), (2, 3), (3, 5), (5, 7), (8, 8), (16, 9), (24, 13), (50, 14), (74, 17), (124, 19)]


def convex_coverage_set(points):
    """The points on the upper envelope of w0 -> (w0, 1 - w0) . p over w0 in [0, 1] (each optimal
    on an interval of weights), ordered by increasing weight of the first objective: the exact
    CCS of a finite set of two-objective points."""
    lines = [(p[0] - p[1], p[1]) for p in points]  # value at w0: slope * w0 + intercept
    cuts = {0.0, 1.0}
    for i, (a1, b1) in enumerate(lines):
        for a2, b2 in lines[i + 1:]:
            if a1 != a2 and 0 < (b2 - b1) / (a1 - a2) < 1:
                cuts.add((b2 - b1) / (a1 - a2))
    cuts = sorted(cuts)
    chosen = []
    for lo, hi in zip(cuts, cuts[1:]):
        mid = (lo + hi) / 2
        i = max(range(len(points)), key=lambda k: lines[k][0] * mid + lines[k][1])
        if not chosen or chosen[-1] != i:
            chosen.append(i)
    return points[chosen]


@pytest.mark.parametrize("gamma", [1.0, 0.99, 0.9])
def test_pareto_front_of_dst_is_the_published_front(gamma):
    env = rpb.make("dst", backend="grid")
    # The discounted return of the shortest path to each treasure: -1 per action, the value on the last.
    published = np.array([[-sum(gamma**t for t in range(n)), gamma ** (n - 1) * v] for v, n in DST_FRONT])
    front = np.array(env.pareto_front(gamma))
    # Discounting can make a deeper treasure dominated by a nearer one (24 by 16 at gamma 0.9).
    undominated = [p for p in published if not any((q >= p).all() and (q > p).any() for q in published)]
    expected = np.array(sorted(undominated, key=lambda p: p[0]))
    assert front.shape == expected.shape, (front, expected)
    np.testing.assert_allclose(front, expected, rtol=0, atol=1e-9)
    # The convex coverage set is its convex part.
    ccs = np.array(env.convex_coverage_set(gamma))
    np.testing.assert_allclose(ccs, convex_coverage_set(published), rtol=0, atol=1e-9)
    if gamma == 1.0:
        np.testing.assert_array_equal(ccs, [[-19, 124], [-1, 1]])


def test_plan_gives_the_optimal_value_for_one_preference():
    p = rpb.plan("dst", [0.2, 0.8], gamma=1.0)
    np.testing.assert_array_equal(p.value, [-19, 124])
    assert p.scalarized == pytest.approx(0.2 * -19 + 0.8 * 124)
    with pytest.raises(ValueError):
        rpb.plan("dst", [0.5, 0.6])


def cli_error(exe, *args):
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    assert r.returncode != 0
    line = r.stderr.strip()
    assert line.startswith("rpb: error: ")
    return line[len("rpb: error: "):]


def test_errors_are_value_errors_with_the_command_lines_messages(rpb_exe, tmp_path):
    bad_map = tmp_path / "bad.map"
    bad_map.write_text("world sar\nmap\nS..\n.x.\nend\n")
    cases = [
        (lambda: rpb.make("nope"), ["simulate", "--world", "nope"]),
        (lambda: rpb.make("dst", backend="nope"), ["simulate", "--world", "dst", "--backend", "nope"]),
        (lambda: rpb.make("sar", map=bad_map), ["simulate", "--world", "sar", "--map", str(bad_map)]),
        (lambda: rpb.make("sar", map=tmp_path / "missing.map"), ["simulate", "--world", "sar", "--map", str(tmp_path / "missing.map")]),
        (lambda: rpb.make("dst", state="nope"), ["simulate", "--world", "dst", "--state", "nope"]),
        (lambda: rpb.make("dst", map=bad_map), ["simulate", "--world", "dst", "--map", str(bad_map)]),
        # The command line's ranges hold for keywords too (rpb/runs/limits.h).
        (lambda: rpb.make("dst", action_seconds=1000), ["simulate", "--world", "dst", "--action-seconds", "1000"]),
        (lambda: rpb.make("dst", mass=2000000), ["simulate", "--world", "dst", "--mass", "2000000"]),
        (lambda: rpb.make("dst", thrust=5), ["simulate", "--world", "dst", "--thrust", "5"]),
    ]
    for make, argv in cases:
        with pytest.raises(ValueError) as e:
            make()
        assert str(e.value) == cli_error(rpb_exe, *argv)
    env = rpb.make("dst", backend="grid")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="out of range"):
        env.step(4)
    with pytest.raises(ValueError):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="render mode"):
        rpb.make("dst", render_mode="human")
    with pytest.raises(TypeError):
        rpb.make("dst", no_such_option=1)


def test_the_api_stands_without_gymnasium():
    script = """
import sys
sys.modules['gymnasium'] = None  # import gymnasium fails
import numpy as np, rpb
assert not rpb.spaces.GYMNASIUM
env = rpb.make('dst', backend='grid')
obs, info = env.reset(seed=3)
assert env.observation_space.n == 110 and obs in env.observation_space and 7 not in rpb.spaces.Discrete(4)
assert env.action_space.sample() in env.action_space and env.action_space.seed(1)
assert env.reward_space.contains(np.array([-1.0, 124.0])) and not env.reward_space.contains(np.array([-2.0, 0.0]))
assert env.reward_space.sample() in env.reward_space and env.reward_space.shape == (2,)
assert env.unwrapped is env and env.spec.id == rpb.env_id('dst') and env.spec.make().reward_dim == 2
obs, r, te, tr, info = env.step(3)
assert te and list(r) == [-1.0, 1.0]
v = rpb.vector.make('dst', 3, backend='grid', seed=1)
o, _ = v.reset()
assert o.shape == (3,) and v.action_space.sample() in v.action_space
print('ok')
"""
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_force_dynamics_from_python_replays_and_reports_its_physics_errors():
    # The same keywords as the command line's: a seed replays, the state holds the velocity class.
    def trajectory():
        env = rpb.make("dst", dynamics="force", friction=3.0, current=0.05, drift=["thrust=10:20,every=2"])
        obs, _ = env.reset(seed=3)
        out = [obs]
        for action in [EAST, EAST, SOUTH, EAST, SOUTH, SOUTH]:
            obs, reward, terminated, truncated, _ = env.step(action)
            out.append((obs, tuple(reward), terminated, truncated))
            if terminated or truncated:
                break
        return env, out

    env, first = trajectory()
    assert first == trajectory()[1]
    assert env.observation_space.n == 110 * 5
    with pytest.raises(ValueError, match="force dynamics needs the bullet backend"):
        rpb.make("dst", dynamics="force", backend="grid")
    with pytest.raises(ValueError, match="unknown dynamics 'jet'"):
        rpb.make("dst", dynamics="jet")


def test_a_scenario_file_gives_the_world_and_its_seed_and_keywords_override_it(rpb_exe, tmp_path):
    scenario = tmp_path / "s.json"
    scenario.write_text('{"world": "dst", "backend": "bullet", "dynamics": "force",\n'
                        ' "physics": {"friction": 3.0}, "seed": 7}\n')
    actions = [EAST, SOUTH, SOUTH, EAST, SOUTH, WEST, SOUTH]

    def trajectory(env, seed=None):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for action in actions:
            obs, reward, terminated, truncated, _ = env.step(action)
            out.append((obs, tuple(reward), terminated, truncated))
            if terminated or truncated:
                break
        return out

    # The file's values and its seed (for the first reset that gives none) ...
    from_file = rpb.make("dst", scenario=scenario)
    assert from_file.observation_space.n == 110 * 5 and from_file.world.backend == "bullet"
    assert trajectory(from_file) == trajectory(rpb.make("dst", backend="bullet", dynamics="force", friction=3.0), 7)
    # ... and a keyword over the file's value, as a command-line option over it.
    assert trajectory(rpb.make("dst", scenario=scenario, friction=5.0)) == trajectory(
        rpb.make("dst", backend="bullet", dynamics="force", friction=5.0), 7)
    # A run takes the file's seed unless it is given one.
    short = dict(algo="sql", runs=1, episodes_per_pref=3, jobs=1, quality=False)
    assert rpb.run("dst", scenario=scenario, **short).summary["seeds"] == rpb.run(
        "dst", backend="bullet", dynamics="force", friction=3.0, seed=7, **short).summary["seeds"]
    # A bad file: the command line's one line, FILE:LINE.
    bad = tmp_path / "bad.json"
    bad.write_text('{"world": "dst",\n "thrusters": 3}\n')
    with pytest.raises(ValueError) as e:
        rpb.make("dst", scenario=bad)
    assert str(e.value) == cli_error(rpb_exe, "simulate", "--scenario", str(bad)) and ":2:" in str(e.value)


def test_a_map_keyword_replaces_the_map_a_scenario_names(tmp_path):
    # The scenario's map is read with it (outputs record its contents); a map= keyword replaces
    # both the name and those contents, as --map does on the command line.
    small = tmp_path / "small.map"
    small.write_text("world dst\nmap\nS.\n.T\nend\nat 1 1 value=2\n")
    scenario = tmp_path / "s.json"
    scenario.write_text('{"world": "dst", "backend": "grid", "map": "small.map"}\n')
    small_states = rpb.make("dst", backend="grid", map=small).observation_space.n
    assert rpb.make("dst", scenario=scenario).observation_space.n == small_states
    other = tmp_path / "other.map"
    other.write_text("world dst\nmap\nS..\n..T\n...\nend\nat 1 2 value=3\n")
    other_states = rpb.make("dst", backend="grid", map=other).observation_space.n
    assert other_states != small_states
    assert rpb.make("dst", scenario=scenario, map=other).observation_space.n == other_states


def test_wrong_types_are_one_line_errors():
    env = rpb.make("dst", backend="grid")
    env.reset(seed=0)
    for action in (1.5, "east", None):
        with pytest.raises(TypeError) as e:
            env.step(action)
        assert "an action must be a whole number" in str(e.value) and "\n" not in str(e.value)
    assert env.step(np.int64(3))[2]  # a NumPy integer is a whole number: south to the first treasure
    with pytest.raises(TypeError) as e:
        rpb.make("sar", dynamics="force", debris=3)
    assert str(e.value) == "world option 'debris' takes str, got 3"
    rpb.make("sar", backend="bullet", dynamics="force", debris=True).reset(seed=1)
    venv = rpb.vector.make("dst", 4, backend="grid", seed=0)
    venv.reset()
    with pytest.raises(TypeError) as e:
        venv.step(np.array([0.5, 1, 2, 3]))
    assert "integer array" in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(ValueError) as e:
        venv.step(np.zeros((2, 2), dtype=np.int64))
    assert "expected 4 actions in one row" in str(e.value)
    venv.step(np.array([0, 1, 2, 3], dtype=np.int32))
