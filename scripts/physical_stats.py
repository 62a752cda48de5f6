#!/usr/bin/env python3
"""RPB against each algorithm under drifting physics: paired Wilcoxon tests with Holm's correction.

Reads the runs.csv of `rpb experiment physical` (one row per world, algorithm and run, the run's
mean loss over its preference changes). Within a world every algorithm meets the same run seeds,
so run k of RPB and run k of another algorithm form a pair (the seeds are checked). Per world it
tests RPB's mean loss against each other algorithm's with the two-sided Wilcoxon signed-rank test
of scripts/plot.py (exact for these sample sizes), and corrects the p-values with Holm's method over
the whole file's comparisons, every world and algorithm together: the experiment is one family, as
every experiment is on docs/RESULTS.md ("How the claims are judged"). It prints a Markdown table
and a verdict line per world.

With --figures DIR it also writes DIR/physical_COLUMN.png from the same tests: a column of two
panels per world, each panel 5.5 × 4 inches at 100 dpi (550 × 400 pixels, so the image is
550 × worlds wide and 800 high). Top: each run's value for RPB and for each other algorithm side
by side, a line joining the two values of a seed pair. Bottom: the paired differences RPB − it,
one point per pair, the median as a bar, coloured where the Holm-corrected p is below --alpha
(blue: RPB lower, red: RPB higher; grey: not separated), the Holm p written above.
Usage: physical_stats.py RUNS_CSV [--column mean_loss|mean_greedy_loss] [--alpha 0.05] [--figures DIR]
Needs Debian's python3-numpy, python3-scipy and python3-matplotlib (through plot.py).
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import COLOURS, holm, paired_test, plt, save  # noqa: E402

PANEL_INCHES = (5.5, 4.0)  # one world's panel: width, height
DPI = 100


class InputError(Exception):
    """A runs.csv that cannot be tested: the message is the one line to print."""


def fmt_p(p):
    """Four decimals, or two significant digits below 0.0001."""
    return f"{p:.4f}" if p >= 1e-4 else f"{p:.1e}"


def read_runs(path, column):
    """The rows of a runs.csv as {(world, algorithm): {run: (seed, value)}} and the worlds in file order."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    need = {"world", "algorithm", "run", "seed", column}
    if not rows or not need <= set(rows[0]):
        raise InputError(f"{path} is no runs.csv of rpb experiment physical "
                         f"(it needs the columns {', '.join(sorted(need))})")
    runs = defaultdict(dict)  # (world, algorithm) -> run -> (seed, value)
    for line, r in enumerate(rows, start=2):
        try:
            run, value = int(r["run"]), float(r[column])
        except (TypeError, ValueError):
            raise InputError(f"{path}:{line}: run must be an integer and {column} a number") from None
        if not math.isfinite(value):
            raise InputError(f"{path}:{line}: {column} is not finite")
        runs[(r["world"], r["algorithm"])][run] = (r["seed"], value)
    return runs, list(dict.fromkeys(r["world"] for r in rows))


def compare(runs, worlds):
    """Per world, RPB's values in run order and, for each other algorithm, its paired values and the
    test: [(world, rpb_values, [(algorithm, values, p, r, mean diff, Holm p)])]. Holm's correction is
    over every world's comparisons together (one family)."""
    out = []
    for w in worlds:
        if (w, "rpb") not in runs:
            raise InputError(f"{w} has no rpb runs")
        base = runs[(w, "rpb")]
        order = sorted(base)
        xs = [base[k][1] for k in order]
        tests = []
        for alg in [alg for (ww, alg) in runs if ww == w and alg != "rpb"]:
            mine = runs[(w, alg)]
            if sorted(mine) != order or any(mine[k][0] != base[k][0] for k in base):
                raise InputError(f"{w}: {alg}'s runs do not meet RPB's seeds, so they are not paired")
            tests.append((alg, [mine[k][1] for k in order], *paired_test(xs, [mine[k][1] for k in order])))
        out.append((w, xs, tests))
    adjusted = iter(holm([t[2] for _, _, tests in out for t in tests]))
    return [(w, xs, [(*t, next(adjusted)) for t in tests]) for w, xs, tests in out]


def print_table(results, column, alpha):
    print(f"| world | algorithm | {column} mean ± sd | RPB lower? | mean paired difference (RPB − it) "
          f"| r | Wilcoxon p | Holm p |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    verdicts = []
    for w, xs, tests in results:
        print(f"| {w} | rpb | {np.mean(xs):.2f} ± {np.std(xs, ddof=1):.2f} | | | | | |")
        better, worse = [], []
        for alg, y, pval, r, diff, ph in tests:
            lower = diff < 0
            print(f"| {w} | {alg} | {np.mean(y):.2f} ± {np.std(y, ddof=1):.2f} | {'yes' if lower else 'no'} "
                  f"| {diff:+.2f} | {r:+.2f} | {fmt_p(pval)} | {fmt_p(ph)} |")
            if ph < alpha:
                (better if lower else worse).append(alg)
        verdicts.append(f"- {w} ({len(xs)} paired runs): RPB significantly lower than "
                        f"{', '.join(better) or 'none'}; significantly higher than {', '.join(worse) or 'none'} "
                        f"(Holm-corrected p < {alpha} over all worlds' tests); the others are not separated.")
    print()
    print("\n".join(verdicts))


def figure(results, column, alpha, folder):
    """DIR/physical_COLUMN.png: per world, the seed pairs (top) and their differences (bottom)."""
    n = len(results)
    fig, axes = plt.subplots(2, n, figsize=(PANEL_INCHES[0] * n, PANEL_INCHES[1] * 2), squeeze=False,
                             layout="constrained")
    for col, (w, xs, tests) in enumerate(results):
        top, bottom = axes[0][col], axes[1][col]
        names = [t[0] for t in tests]
        for i, (alg, y, *_rest) in enumerate(tests):
            left, right = 2 * i, 2 * i + 1
            for a, b in zip(xs, y):
                top.plot([left, right], [a, b], color="#bbbbbb", linewidth=0.6, zorder=1)
            top.scatter([left] * len(xs), xs, s=9, color=COLOURS["rpb"], zorder=2)
            top.scatter([right] * len(y), y, s=9, color=COLOURS.get(alg, "#444444"), zorder=2)
        top.set_xticks([2 * i + 0.5 for i in range(len(names))], [f"rpb | {a}" for a in names], fontsize=8)
        top.set_title(f"{w}: {column} per run, seed pairs joined ({len(xs)} runs)", fontsize=9)
        top.set_ylabel(f"{column} per run")
        bottom.axhline(0, color="#555555", linewidth=0.8)
        for i, (alg, y, pval, r, diff, ph) in enumerate(tests):
            d = np.asarray(xs) - np.asarray(y)
            colour = "#999999" if not ph < alpha else (COLOURS["rpb"] if diff < 0 else "#d62728")
            jitter = (np.arange(len(d)) % 7 - 3) * 0.04
            bottom.scatter(i + jitter, d, s=9, color=colour, zorder=2)
            bottom.plot([i - 0.3, i + 0.3], [np.median(d)] * 2, color="black", linewidth=2, zorder=3)
            bottom.annotate(f"Holm p {fmt_p(ph)}{' *' if ph < alpha else ''}", (i, 1),
                            xycoords=("data", "axes fraction"), xytext=(0, -10), textcoords="offset points",
                            ha="center", fontsize=7)
        bottom.set_xticks(range(len(names)), names, fontsize=8)
        bottom.set_xlim(-0.6, len(names) - 0.4)
        lo, hi = bottom.get_ylim()
        bottom.set_ylim(lo, hi + 0.12 * (hi - lo))
        bottom.set_title(f"{w}: paired differences rpb − it (bar: median; * Holm p < {alpha})", fontsize=9)
        bottom.set_ylabel(f"{column}, rpb − it (negative: rpb lower)")
    save(fig, folder, f"physical_{column}", exts=("png",), dpi=DPI, tight=False)
    return os.path.join(folder, f"physical_{column}.png")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs_csv")
    p.add_argument("--column", default="mean_loss", choices=["mean_loss", "mean_greedy_loss"])
    p.add_argument("--alpha", type=float, default=0.05)
    p.add_argument("--figures", metavar="DIR", help="also write DIR/physical_COLUMN.png")
    a = p.parse_args()
    try:
        results = compare(*read_runs(a.runs_csv, a.column))
    except InputError as e:
        sys.exit(f"physical_stats.py: {e}")
    print_table(results, a.column, a.alpha)
    if a.figures:
        try:
            os.makedirs(a.figures, exist_ok=True)
            print(f"wrote {figure(results, a.column, a.alpha, a.figures)}")
        except OSError as e:
            sys.exit(f"physical_stats.py: cannot write {a.figures}: {e.strerror}")


if __name__ == "__main__":
    main()
