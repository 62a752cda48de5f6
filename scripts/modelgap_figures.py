#!/usr/bin/python3
"""Figures of the model gap: the grid model's exact plan and the learned policies, per setting.

Reads the CSV of `rpb modelgap` (docs/measurements.md, "The model gap": one row per world, setting,
policy and preference, with the mean w·R over the episodes, its standard error and the planner's
value `planned`) and writes DIR/modelgap_WORLD.png per world, in the CSV's order of worlds: one
panel per preference (three to a row, at most; each panel 4 × 3.2 inches at 100 dpi, so a world
of nine preferences is a 1200 × 960 pixel image), the settings along the x axis in the CSV's
order, the plan's w·R (filled circle) and each learned policy's (open marker) with one standard
error bars, and the planner's value as a dashed line: a point below the line is the return the
setting costs against the plan's own model.
Usage: /usr/bin/python3 scripts/modelgap_figures.py MODELGAP_CSV DIR
Needs Debian's python3-matplotlib and python3-numpy (through plot.py).
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import COLOURS, plt, save  # noqa: E402

PANEL_INCHES = (4.0, 3.2)  # one preference's panel: width, height
COLUMNS = 3  # panels per row
DPI = 100
PLAN = "plan"  # the policy column's name for the grid model's exact plan (`rpb modelgap`)
NEED = ("world", "setting", "policy", "w", "scalarized", "standard_error", "planned")


class InputError(Exception):
    """A CSV that cannot be drawn: the message is the one line to print."""


def read_gap(path):
    """{world: {w: {"planned": value, (setting, policy): (w·R, standard error)}}}, the settings and
    policies in file order."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    if not rows or not set(NEED) <= set(rows[0]):
        raise InputError(f"{path} is no CSV of rpb modelgap (it needs the columns {', '.join(NEED)})")
    gap = defaultdict(dict)
    settings, policies = {}, {}
    for line, r in enumerate(rows, start=2):
        try:
            mean, se, planned = (float(r[k]) for k in ("scalarized", "standard_error", "planned"))
        except (TypeError, ValueError):
            raise InputError(f"{path}:{line}: scalarized, standard_error and planned must be numbers") from None
        if not all(math.isfinite(x) for x in (mean, se, planned)) or se < 0:
            raise InputError(f"{path}:{line}: scalarized, standard_error and planned must be finite, "
                             f"standard_error not negative")
        cell = gap[r["world"]].setdefault(r["w"], {"planned": planned})
        if cell["planned"] != planned:
            raise InputError(f"{path}:{line}: {r['world']} at w = {r['w']} has two planned values")
        cell[(r["setting"], r["policy"])] = (mean, se)
        settings[r["setting"]] = policies[r["policy"]] = None
    if PLAN not in policies:
        raise InputError(f"{path} has no rows of the policy {PLAN}")
    return gap, list(settings), list(policies)


def world_figure(world, prefs, settings, policies, folder):
    """DIR/modelgap_WORLD.png: a panel per preference."""
    rows = math.ceil(len(prefs) / COLUMNS)
    cols = min(COLUMNS, len(prefs))
    fig, axes = plt.subplots(rows, cols, figsize=(PANEL_INCHES[0] * cols, PANEL_INCHES[1] * rows), squeeze=False,
                             layout="constrained")
    for i, ax in enumerate(axes.flat):
        if i >= len(prefs):
            ax.set_axis_off()
            continue
        w, cell = list(prefs.items())[i]
        ax.axhline(cell["planned"], color="black", linestyle="--", linewidth=0.9)
        for j, policy in enumerate(policies):
            xs = [k for k, s in enumerate(settings) if (s, policy) in cell]
            if not xs:
                continue
            ys = [cell[(settings[k], policy)] for k in xs]
            shift = (j - (len(policies) - 1) / 2) * 0.18
            plan = policy == PLAN
            colour = "#000000" if plan else COLOURS.get(policy, "#d62728")
            ax.errorbar([k + shift for k in xs], [m for m, _ in ys], yerr=[s for _, s in ys], fmt="o" if plan else "s",
                        markersize=4, capsize=3, color=colour, markerfacecolor=colour if plan else "white")
        ax.set_xticks(range(len(settings)), settings, rotation=35, ha="right", fontsize=7)
        ax.set_xlim(-0.5, len(settings) - 0.5)
        ax.set_title(f"{world}, w = ({w.replace(' ', ', ')})", fontsize=9)
        ax.set_ylabel("w·R (± 1 SE)", fontsize=8)
        ax.tick_params(axis="y", labelsize=7)
    learned = ", ".join(f"{p} (open square: learned in the setting)" for p in policies if p != PLAN)
    fig.suptitle(f"{world}: {PLAN} (filled circle: the grid model's exact plan played in the setting), {learned}; "
                 f"dashed: the planner's value; bars ± 1 standard error", fontsize=8)
    save(fig, folder, f"modelgap_{world}", exts=("png",), dpi=DPI, tight=False)
    return os.path.join(folder, f"modelgap_{world}.png")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("modelgap_csv")
    p.add_argument("dir")
    a = p.parse_args()
    try:
        gap, settings, policies = read_gap(a.modelgap_csv)
    except InputError as e:
        sys.exit(f"modelgap_figures.py: {e}")
    try:
        os.makedirs(a.dir, exist_ok=True)
        for world, prefs in gap.items():
            print(f"wrote {world_figure(world, prefs, settings, policies, a.dir)}")
    except OSError as e:
        sys.exit(f"modelgap_figures.py: cannot write {a.dir}: {e.strerror}")


if __name__ == "__main__":
    main()
