#!/usr/bin/env python3
"""RPB against each algorithm under drifting physics: paired Wilcoxon tests with Holm's correction.

Reads the runs.csv of `rpb experiment physical` (one row per world, algorithm and run, the run's
mean loss over its preference changes). Within a world every algorithm meets the same run seeds,
so run k of RPB and run k of another algorithm form a pair (the seeds are checked). Per world it
tests RPB's mean loss against each other algorithm's with the two-sided Wilcoxon signed-rank test
of scripts/plot.py (exact for these sample sizes), and corrects the world's p-values with Holm's
method over its comparisons, as the paper experiments' verdicts do (docs/experiments.md). It
prints a Markdown table and a verdict line per world.
Usage: physical_stats.py RUNS_CSV [--column mean_loss|mean_greedy_loss] [--alpha 0.05]
Needs Debian's python3-numpy, python3-scipy and python3-matplotlib (through plot.py).
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import holm, paired_test  # noqa: E402


def fmt_p(p):
    """Four decimals, or two significant digits below 0.0001."""
    return f"{p:.4f}" if p >= 1e-4 else f"{p:.1e}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs_csv")
    p.add_argument("--column", default="mean_loss", choices=["mean_loss", "mean_greedy_loss"])
    p.add_argument("--alpha", type=float, default=0.05)
    a = p.parse_args()
    try:
        rows = list(csv.DictReader(open(a.runs_csv)))
    except OSError as e:
        sys.exit(f"physical_stats.py: cannot read {a.runs_csv}: {e.strerror}")
    need = {"world", "algorithm", "run", "seed", a.column}
    if not rows or not need <= set(rows[0]):
        sys.exit(f"physical_stats.py: {a.runs_csv} is no runs.csv of rpb experiment physical "
                 f"(it needs the columns {', '.join(sorted(need))})")
    runs = defaultdict(dict)  # (world, algorithm) -> run -> (seed, value)
    for r in rows:
        runs[(r["world"], r["algorithm"])][int(r["run"])] = (r["seed"], float(r[a.column]))
    worlds = list(dict.fromkeys(r["world"] for r in rows))
    print(f"| world | algorithm | {a.column} mean ± sd | RPB lower? | mean paired difference (RPB − it) "
          f"| r | Wilcoxon p | Holm p |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    verdicts = []
    for w in worlds:
        if (w, "rpb") not in runs:
            sys.exit(f"physical_stats.py: {w} has no rpb runs")
        base = runs[(w, "rpb")]
        others = [alg for (ww, alg) in runs if ww == w and alg != "rpb"]
        tests = []
        for alg in others:
            mine = runs[(w, alg)]
            if sorted(mine) != sorted(base) or any(mine[k][0] != base[k][0] for k in base):
                sys.exit(f"physical_stats.py: {w}: {alg}'s runs do not meet RPB's seeds, so they are not paired")
            order = sorted(base)
            x = [base[k][1] for k in order]
            y = [mine[k][1] for k in order]
            tests.append((alg, y, *paired_test(x, y)))
        adjusted = holm([t[2] for t in tests])
        xs = [base[k][1] for k in sorted(base)]
        print(f"| {w} | rpb | {np.mean(xs):.2f} ± {np.std(xs, ddof=1):.2f} | | | | | |")
        better, worse = [], []
        for (alg, y, pval, r, diff), ph in zip(tests, adjusted):
            lower = diff < 0
            print(f"| {w} | {alg} | {np.mean(y):.2f} ± {np.std(y, ddof=1):.2f} | {'yes' if lower else 'no'} "
                  f"| {diff:+.2f} | {r:+.2f} | {fmt_p(pval)} | {fmt_p(ph)} |")
            if ph < a.alpha:
                (better if lower else worse).append(alg)
        verdicts.append(f"- {w} ({len(xs)} paired runs): RPB significantly lower than "
                        f"{', '.join(better) or 'none'}; significantly higher than {', '.join(worse) or 'none'} "
                        f"(Holm-corrected p < {a.alpha}); the others are not separated.")
    print()
    print("\n".join(verdicts))


if __name__ == "__main__":
    main()
