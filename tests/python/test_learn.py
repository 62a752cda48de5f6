"""rpb.run: the same run set as `rpb run` (episodes and coverage sets), its summary, loading a
saved coverage set and acting with it, and the command line's messages for bad arguments;
rpb.experiment: the same folder as `rpb experiment`."""

import json
import os
import subprocess

import numpy as np
import pandas as pd
import pytest

import rpb
from test_env import cli_error

ARGS = dict(world="dst", backend="grid", algo="rpb", runs=2, episodes_per_pref=40, seed=3)


def cli_run(exe, out, **kw):
    argv = [exe, "run", "--out", str(out), "--force"]
    for k, v in kw.items():
        argv += [f"--{k.replace('_', '-')}", str(v)]
    subprocess.run(argv, check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def run_set():
    return rpb.run(**ARGS, jobs=2)


def test_a_run_set_equals_rpb_runs(rpb_exe, tmp_path, run_set):
    out = cli_run(rpb_exe, tmp_path / "run", **ARGS)
    cli = pd.read_csv(out / "episodes.csv", float_precision="round_trip")
    ours = run_set.episodes
    assert isinstance(ours, pd.DataFrame) and list(ours.columns) == list(cli.columns)
    for column in cli.columns:
        np.testing.assert_array_equal(ours[column].to_numpy(dtype=float), cli[column].to_numpy(dtype=float), err_msg=column)
    for r in range(ARGS["runs"]):
        saved = rpb.load_coverage_set(out / "policies" / f"run-{r:03}.rpbcs")
        assert saved == run_set.coverage_sets[r]


def test_results_do_not_depend_on_jobs(run_set):
    again = rpb.run(**ARGS, jobs=1)
    for k, v in run_set.episode_arrays.items():
        np.testing.assert_array_equal(v, again.episode_arrays[k])


def test_summary(run_set):
    s = run_set.summary
    p = s["preferences"].shape[0]
    assert s["preferences"].shape == (p, 2) and s["seeds"].shape == (2,)
    assert s["gamma_c"]["runs"].shape == (2, p) and s["loss"]["runs"].shape == (2, p - 1)
    np.testing.assert_allclose(s["loss"]["mean"], s["loss"]["runs"].mean(axis=0))
    np.testing.assert_allclose(s["loss"]["runs"], s["gamma_c"]["runs"][:, :-1] - s["gamma_l"]["runs"][:, 1:])
    assert len(s["mean_loss"]) == 2 and "hypervolume" in s["coverage_quality"]
    assert run_set.episode_arrays["steps"].dtype == np.int64
    assert len(run_set.episode_arrays["run"]) == 2 * p * ARGS["episodes_per_pref"]


def test_save_load_and_act_with_a_coverage_set(tmp_path, run_set):
    cs = run_set.coverage_sets[0]
    assert cs.world == "dst" and cs.algorithm == "rpb" and len(cs) >= 1
    path = tmp_path / "cs.rpbcs"
    rpb.save_coverage_set(cs, path)
    loaded = rpb.load_coverage_set(path)
    assert loaded == cs
    env = rpb.make(loaded.world, backend="grid", state=loaded.state)
    policy = loaded.policy([0.2, 0.8])
    obs, _ = env.reset(seed=0)
    for _ in range(env.world.step_limit):
        obs, reward, terminated, truncated, _ = env.step(policy(obs))
        if terminated or truncated:
            break
    assert 0 <= policy(obs) < 4
    with pytest.raises(ValueError):
        loaded.policy([0.2, 0.2])
    (tmp_path / "bad.rpbcs").write_bytes(b"not a coverage set")
    with pytest.raises(ValueError, match="bad.rpbcs"):
        rpb.load_coverage_set(tmp_path / "bad.rpbcs")


def test_bad_arguments_raise_the_command_lines_messages(rpb_exe, tmp_path):
    out = str(tmp_path / "x")
    cases = [
        (dict(algo="nope"), ["--algo", "nope"]),
        (dict(config="nope"), ["--config", "nope"]),
        (dict(distance="nope"), ["--distance", "nope"]),
        (dict(prefs=str(tmp_path / "missing.txt")), ["--prefs", str(tmp_path / "missing.txt")]),
        (dict(runs=20000), ["--runs", "20000"]),  # the command line's ranges hold for keywords too
        (dict(alpha=0), ["--alpha", "0"]),
    ]
    for kw, argv in cases:
        with pytest.raises(ValueError) as e:
            rpb.run("dst", backend="grid", episodes_per_pref=10, **kw)
        assert str(e.value) == cli_error(rpb_exe, "run", "--world", "dst", "--backend", "grid", "--episodes-per-pref", "10",
                                         "--out", out, *argv)
    with pytest.raises(TypeError):
        rpb.run("dst", no_such_option=1)


def _folder(root):
    """Every file under `root` by its relative path, with its bytes."""
    files = {}
    for folder, _, names in os.walk(root):
        for name in names:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                files[os.path.relpath(path, root)] = f.read()
    return files


def test_experiment_writes_the_command_lines_folder_byte_for_byte(tmp_path, rpb_exe):
    # The same experiment through Python and through `rpb experiment`: every file the same, byte
    # for byte, but timing.json, whose seconds are the wall time of each run (its keys agree).
    wrote = rpb.experiment("phi", world="dst", backend="grid", scale="quick", seed=3, jobs=2,
                           out=tmp_path / "py")
    assert wrote == f"wrote {tmp_path / 'py'}/{{results.json,runs.csv,prefs.csv}}"
    subprocess.run([rpb_exe, "experiment", "phi", "--world", "dst", "--backend", "grid", "--scale", "quick",
                    "--seed", "3", "--jobs", "1", "--out", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    py, cli = _folder(tmp_path / "py"), _folder(tmp_path / "cli")
    assert sorted(py) == sorted(cli)
    assert len(py) > 10
    for name in py:
        if name == "timing.json":
            assert json.loads(py[name]).keys() == json.loads(cli[name]).keys()
        else:
            assert py[name] == cli[name], name


def test_experiment_refuses_bad_options_with_the_command_lines_message(tmp_path):
    with pytest.raises(ValueError, match="unknown scale 'huge' \\(expected paper or quick\\)"):
        rpb.experiment("phi", world="dst", backend="grid", scale="huge", out=tmp_path / "x")
    with pytest.raises(TypeError, match="unknown experiment option 'colour'"):
        rpb.experiment("phi", colour="red", out=tmp_path / "x")
    assert not (tmp_path / "x").exists()
