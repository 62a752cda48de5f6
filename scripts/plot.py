#!/usr/bin/python3
"""Figures and statistics of an `rpb experiment` folder, like the paper's.

Usage: /usr/bin/python3 scripts/plot.py DIR [--backend-label LABEL]

Reads DIR/runs.csv and DIR/prefs.csv and writes into DIR/figures/ (PNG and SVG):
  phi.*            box plots of each run's mean loss after a preference change, per phi value
  robustness.*     mean and standard deviation of the sum of per-preference medians, per metric
  distance.*       the same per distance function
  stationary.*     per preference: average reward of the last 50 episodes (Gamma_c), and the
  nonstationary.*  loss after each change, per algorithm, for each world
and DIR/figures/tables.md: Welch's t-tests (p < 0.05) between RPB and each other algorithm per
world and setting, the best phi / metric / distance per world, and coverage-set quality.
Needs Debian's python3-matplotlib and python3-scipy.
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scipy import stats  # noqa: E402

WORLDS = ["sar", "dst", "rg"]
ALGOS = ["rpb", "rfpb", "ols", "tlo", "sql"]
COLOURS = {"rpb": "#1f77b4", "rfpb": "#2ca02c", "ols": "#ff7f0e", "tlo": "#9467bd", "sql": "#7f7f7f"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def by(rows, *keys):
    out = defaultdict(list)
    for r in rows:
        out[tuple(r[k] for k in keys)].append(r)
    return out


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def sd(xs):
    if len(xs) < 2:
        return 0.0
    m = mean(xs)
    return (sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) ** 0.5


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def conditions(rows, experiment, world):
    seen = []
    for r in rows:
        if r["experiment"] == experiment and r["world"] == world and r["condition"] not in seen:
            seen.append(r["condition"])
    return seen


def sweep_figures(runs, out, label, lines):
    groups = by(runs, "experiment", "world", "condition")
    worlds = [w for w in WORLDS if any(r["world"] == w for r in runs)]
    if any(r["experiment"] == "phi" for r in runs):
        fig, axes = plt.subplots(1, len(worlds), figsize=(5 * len(worlds), 4), squeeze=False)
        lines.append("\n## Best threshold phi per world (lowest mean loss)\n")
        lines.append("| world | best phi | its mean loss | paper's choice |")
        lines.append("| --- | --- | --- | --- |")
        for ax, w in zip(axes[0], worlds):
            conds = conditions(runs, "phi", w)
            data = [[float(r["mean_loss"]) for r in groups[("phi", w, c)]] for c in conds]
            ax.boxplot(data, labels=[c.replace("phi-", "") for c in conds])
            ax.set_title(f"{w}: loss after a preference change ({label})")
            ax.set_xlabel("phi")
            ax.set_ylabel("mean loss per run")
            best = min(range(len(conds)), key=lambda i: mean(data[i]))
            lines.append(f"| {w} | {conds[best].replace('phi-', '')} | {mean(data[best]):.3f} | {0.25 if w == 'sar' else 0.15} |")
        save(fig, out, "phi")
    for experiment, title in (("robustness", "robustness metric"), ("distance", "distance function")):
        if not any(r["experiment"] == experiment for r in runs):
            continue
        fig, axes = plt.subplots(1, len(worlds), figsize=(5 * len(worlds), 4), squeeze=False)
        lines.append(f"\n## Sum of per-preference median rewards per {title} (mean ± sd over runs)\n")
        conds_all = conditions(runs, experiment, worlds[0])
        lines.append("| world | " + " | ".join(conds_all) + " | best" + (" (regret aside)" if experiment == "robustness" else "") + " |")
        lines.append("| --- " * (len(conds_all) + 2) + "|")
        for ax, w in zip(axes[0], worlds):
            conds = conditions(runs, experiment, w)
            values = [[float(r["sum_median"]) for r in groups[(experiment, w, c)]] for c in conds]
            ax.bar(conds, [mean(v) for v in values], yerr=[sd(v) for v in values], capsize=4, color="#1f77b4")
            ax.set_title(f"{w}: {title} ({label})")
            ax.set_ylabel("sum of medians")
            ax.tick_params(axis="x", rotation=30)
            eligible = [i for i, c in enumerate(conds) if c != "regret"]
            best = max(eligible, key=lambda i: mean(values[i]))
            cells = " | ".join(f"{mean(v):.2f} ± {sd(v):.2f}" for v in values)
            lines.append(f"| {w} | {cells} | {conds[best]} |")
        save(fig, out, experiment)


def comparison_figures(runs, prefs, out, label, lines):
    groups = by(prefs, "experiment", "world", "condition")
    run_groups = by(runs, "experiment", "world", "condition")
    for experiment in ("stationary", "nonstationary"):
        if not any(r["experiment"] == experiment for r in runs):
            continue
        worlds = [w for w in WORLDS if any(r["world"] == w and r["experiment"] == experiment for r in runs)]
        fig, axes = plt.subplots(2, len(worlds), figsize=(5 * len(worlds), 8), squeeze=False)
        for col, w in enumerate(worlds):
            for algo in ALGOS:
                rows = groups.get((experiment, w, algo), [])
                if not rows:
                    continue
                per = by(rows, "pref_index")
                idx = sorted(per, key=lambda k: int(k[0]))
                gc = [mean([float(r["gamma_c"]) for r in per[k]]) for k in idx]
                loss = [mean([float(r["loss"]) for r in per[k]]) for k in idx[1:]]
                xs = [int(k[0]) + 1 for k in idx]
                axes[0][col].plot(xs, gc, marker="o", label=algo, color=COLOURS[algo])
                axes[1][col].plot(xs[1:], loss, marker="o", label=algo, color=COLOURS[algo])
            axes[0][col].set_title(f"{w}, {experiment} ({label})")
            axes[0][col].set_ylabel("average reward, last 50 episodes")
            axes[1][col].set_ylabel("loss after the change to P_k")
            axes[1][col].set_xlabel("preference P_k")
            axes[0][col].legend(fontsize=8)
        save(fig, out, experiment)

        lines.append(f"\n## {experiment.capitalize()}: RPB against each algorithm (Welch's t-test, p < 0.05)\n")
        lines.append("Per run: the average reward of the last 50 episodes averaged over the nine preferences, and the mean loss after a change.\n")
        lines.append("| world | algorithm | avg reward (mean ± sd) | RPB | p | loss (mean ± sd) | RPB | p |")
        lines.append("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for w in worlds:
            rpb = run_groups.get((experiment, w, "rpb"), [])
            rpb_g = [float(r["mean_gamma_c"]) for r in rpb]
            rpb_l = [float(r["mean_loss"]) for r in rpb]
            for algo in ALGOS[1:]:
                other = run_groups.get((experiment, w, algo), [])
                if not other or not rpb:
                    continue
                g = [float(r["mean_gamma_c"]) for r in other]
                l_ = [float(r["mean_loss"]) for r in other]
                pg = stats.ttest_ind(rpb_g, g, equal_var=False).pvalue if len(g) > 1 else float("nan")
                pl = stats.ttest_ind(rpb_l, l_, equal_var=False).pvalue if len(l_) > 1 else float("nan")
                star = lambda p: f"{p:.3g}" + (" *" if p < 0.05 else "")  # noqa: E731
                lines.append(f"| {w} | {algo} | {mean(g):.3f} ± {sd(g):.3f} | {mean(rpb_g):.3f} | {star(pg)} | "
                             f"{mean(l_):.3f} ± {sd(l_):.3f} | {mean(rpb_l):.3f} | {star(pl)} |")
        lines.append(f"\n### {experiment.capitalize()}: coverage-set quality against the exact CCS (mean over runs)\n")
        lines.append("| world | algorithm | hypervolume | expected utility | max utility loss | cardinality |")
        lines.append("| --- | --- | --- | --- | --- | --- |")
        for w in worlds:
            for algo in ALGOS:
                rows = [r for r in run_groups.get((experiment, w, algo), []) if r["hypervolume"]]
                if not rows:
                    continue
                f = lambda k: mean([float(r[k]) for r in rows])  # noqa: E731
                lines.append(f"| {w} | {algo} | {f('hypervolume'):.2f} | {f('expected_utility'):.3f} | "
                             f"{f('max_utility_loss'):.3f} | {f('cardinality'):.2f} |")


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        sys.exit(2)
    folder = sys.argv[1]
    label = sys.argv[3] if len(sys.argv) > 3 and sys.argv[2] == "--backend-label" else os.path.basename(os.path.normpath(folder))
    for name in ("runs.csv", "prefs.csv"):
        if not os.path.exists(os.path.join(folder, name)):
            sys.exit(f"plot.py: {folder} has no {name} (is the experiment finished or merged?)")
    runs, prefs = read(os.path.join(folder, "runs.csv")), read(os.path.join(folder, "prefs.csv"))
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    lines = [f"# Tables of {folder}"]
    sweep_figures(runs, out, label, lines)
    comparison_figures(runs, prefs, out, label, lines)
    with open(os.path.join(out, "tables.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {out}/ (figures and tables.md)")


if __name__ == "__main__":
    main()
