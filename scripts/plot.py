#!/usr/bin/python3
"""Figures and statistics of an `rpb experiment` folder, as the paper presents them.

Usage: /usr/bin/python3 scripts/plot.py DIR [--label LABEL]

Reads DIR/results.json, DIR/runs.csv and DIR/prefs.csv; writes into DIR/figures/ (PNG and SVG):
  phi.*                     box plots of each run's mean loss after a change, per threshold
  robustness.*              sum of per-preference median rewards per metric (mean, sd bars)
  distance.*                per distance: mean loss (sd bars) against its own threshold grid,
                            and the sum of medians at each distance's best threshold
  {stationary,nonstationary}_{reward,loss}.*          online scoring (the paper's), per preference
  {stationary,nonstationary}_greedy_{reward,loss}.*   greedy scoring, per preference
  baselines.*               SQ-L re-initialised vs SQ-L keeping its policy (uniform preferences)
  init.*                    sensitivity of the average reward to the initial values
and DIR/figures/tables.md (every table) and DIR/figures/stats.csv (every test, one per row).

Statistics (docs/experiments.md): per preference, mean and sample sd over runs; runs are paired by
seed across the conditions of an experiment, so differences are tested with the two-sided
Wilcoxon signed-rank test on the paired runs; p-values are Holm-corrected within each family
(an experiment, a metric and a scoring: every world, algorithm and preference together);
effect sizes are the matched-pairs rank-biserial correlation r and the mean paired difference.
Needs Debian's python3-matplotlib, python3-numpy and python3-scipy.
"""
import csv
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

ALPHA = 0.05
# The comparisons' algorithms and their controls (rpb-never: RPB with phi above every change).
ALGOS = ["rpb", "rfpb", "ols", "tlo", "sql", "sql-keep", "rpb-never"]
COLOURS = {"rpb": "#1f77b4", "rfpb": "#2ca02c", "ols": "#ff7f0e", "tlo": "#9467bd", "sql": "#7f7f7f",
           "sql-keep": "#8c564b", "rpb-never": "#17becf"}
# (column in prefs.csv, label, larger is better, per change rather than per preference)
METRICS = {
    "reward": ("gamma_c", "average reward, last 50 episodes (online)", True, False),
    "loss": ("loss", "loss after the change (online)", False, True),
    "greedy_reward": ("greedy_end", "greedy reward after the block", True, False),
    "greedy_loss": ("greedy_loss", "greedy loss after the change", False, True),
}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(x):
    return float(x) if x not in ("", None) else float("nan")


def mean_sd(xs):
    xs = [x for x in xs if not np.isnan(x)]
    if not xs:
        return float("nan"), float("nan")
    return float(np.mean(xs)), float(np.std(xs, ddof=1)) if len(xs) > 1 else 0.0


def save(fig, out, name, exts=("png", "svg"), dpi=110, tight=True):
    """Write fig as out/name.EXT for each of exts and close it. tight crops to the drawing; without
    it the file keeps the figure's own size (figsize × dpi pixels)."""
    for ext in exts:
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=dpi, bbox_inches="tight" if tight else None)
    plt.close(fig)


def paired_test(a, b):
    """Two-sided Wilcoxon signed-rank test of paired samples a, b: (p, rank-biserial r, mean diff)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    d = d[~np.isnan(d)]
    if len(d) == 0:
        return float("nan"), float("nan"), float("nan")
    nonzero = d[d != 0]
    if len(nonzero) == 0:
        return 1.0, 0.0, 0.0
    ranks = stats.rankdata(np.abs(nonzero))
    r = (ranks[nonzero > 0].sum() - ranks[nonzero < 0].sum()) / ranks.sum()
    p = stats.wilcoxon(nonzero, zero_method="wilcox", alternative="two-sided").pvalue if len(nonzero) > 0 else 1.0
    return float(p), float(r), float(d.mean())


def holm(ps):
    """Holm-adjusted p-values, in the input order (NaN stays NaN)."""
    idx = [i for i, p in enumerate(ps) if not np.isnan(p)]
    order = sorted(idx, key=lambda i: ps[i])
    out = [float("nan")] * len(ps)
    running = 0.0
    m = len(order)
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * ps[i]))
        out[i] = running
    return out


class Data:
    def __init__(self, folder):
        self.folder = folder
        self.results = json.load(open(os.path.join(folder, "results.json")))
        self.runs = read_csv(os.path.join(folder, "runs.csv"))
        self.prefs = read_csv(os.path.join(folder, "prefs.csv"))
        self.plan = self.results["plan"]
        self.worlds = self.plan["worlds"]
        self.cells = {(c["experiment"], c["world"], c["condition"]): c for c in self.results["cells"]}
        self.run_index = defaultdict(list)
        for r in self.runs:
            self.run_index[(r["experiment"], r["world"], r["condition"])].append(r)
        self.pref_index = defaultdict(list)
        for r in self.prefs:
            self.pref_index[(r["experiment"], r["world"], r["condition"], int(r["pref_index"]))].append(r)

    def has(self, experiment):
        return any(k[0] == experiment for k in self.cells)

    def conditions(self, experiment, world):
        return [k[2] for k in self.cells if k[0] == experiment and k[1] == world and "skipped" not in self.cells[k]]

    def run_values(self, experiment, world, condition, column):
        rows = sorted(self.run_index[(experiment, world, condition)], key=lambda r: int(r["run"]))
        return [num(r[column]) for r in rows]

    def pref_values(self, experiment, world, condition, p, column):
        rows = sorted(self.pref_index[(experiment, world, condition, p)], key=lambda r: int(r["run"]))
        return [num(r[column]) for r in rows]

    def preferences(self, experiment, world, condition):
        return sorted({k[3] for k in self.pref_index if k[:3] == (experiment, world, condition)})


# ---------------------------------------------------------------------------------------------
# Sweeps


def best_with_ties(data, experiment, world, conds, column, larger_better, family, lines):
    """The best condition by mean of `column`, and the paired tests of it against each other."""
    values = {c: data.run_values(experiment, world, c, column) for c in conds}
    means = {c: mean_sd(v)[0] for c, v in values.items()}
    pick = max if larger_better else min
    best = pick(conds, key=lambda c: means[c])
    tests = []
    for c in conds:
        if c == best:
            continue
        p, r, diff = paired_test(values[best], values[c])
        tests.append((c, p, r, diff))
    adjusted = holm([t[1] for t in tests])
    ties = [t[0] for t, q in zip(tests, adjusted) if not (q < ALPHA)]
    for (c, p, r, diff), q in zip(tests, adjusted):
        family.append({"experiment": experiment, "world": world, "metric": column, "scoring": "run",
                       "a": best, "b": c, "pref": "", "n": len(values[c]), "mean_a": means[best],
                       "mean_b": means[c], "diff": diff, "p": p, "p_holm": q, "r": r,
                       "significant": int(q < ALPHA)})
    return best, means, ties


def phi_figure(data, out, label, lines, tests):
    worlds = [w for w in data.worlds if data.conditions("phi", w)]
    fig, axes = plt.subplots(1, len(worlds), figsize=(5.2 * len(worlds), 4.2), squeeze=False)
    lines.append("\n## Threshold phi (RPB, Euclidean): mean loss after a change, per run\n")
    lines.append("Lowest mean loss is best (the paper's criterion). `ties`: thresholds whose runs do not differ "
                 "from the best's (paired Wilcoxon, Holm-corrected within the world, p >= 0.05).\n")
    lines.append("| world | best phi | mean loss ± sd | bootstrapping changes at best | statistically tied with |")
    lines.append("| --- | --- | --- | --- | --- |")
    for ax, w in zip(axes[0], worlds):
        conds = data.conditions("phi", w)
        vals = [data.run_values("phi", w, c, "mean_loss") for c in conds]
        ax.boxplot(vals, labels=[c.replace("phi-", "") for c in conds])
        boots = [data.cells[("phi", w, c)]["bootstraps"]["mean"] for c in conds]
        for i, b in enumerate(boots):
            ax.annotate(f"{b:g}", (i + 1, 0), xycoords=("data", "axes fraction"), xytext=(0, 3),
                        textcoords="offset points", ha="center", fontsize=7, color="#555")
        ax.set_title(f"{w}: loss after a change ({label})")
        ax.set_xlabel("phi (grey: changes that bootstrap, of 8)")
        ax.set_ylabel("mean loss per run")
        best, means, ties = best_with_ties(data, "phi", w, conds, "mean_loss", False, tests, lines)
        m, s = mean_sd(data.run_values("phi", w, best, "mean_loss"))
        lines.append(f"| {w} | {best.replace('phi-', '')} | {m:.3f} ± {s:.3f} | "
                     f"{data.cells[('phi', w, best)]['bootstraps']['mean']:g} | "
                     f"{', '.join(t.replace('phi-', '') for t in ties) or 'none'} |")
    save(fig, out, "phi")


def bar_sweep(data, experiment, conds_of, out, name, title, label, lines, tests):
    worlds = [w for w in data.worlds if data.conditions(experiment, w)]
    fig, axes = plt.subplots(1, len(worlds), figsize=(5.2 * len(worlds), 4.2), squeeze=False)
    header = None
    for ax, w in zip(axes[0], worlds):
        conds = conds_of(w)
        vals = [data.run_values(experiment, w, c, "sum_median") for c in conds]
        ms = [mean_sd(v) for v in vals]
        names = [c.split("-phi-")[0] for c in conds]
        ax.bar(names, [m for m, _ in ms], yerr=[s for _, s in ms], capsize=4, color="#1f77b4")
        lo = min(m - s for m, s in ms)
        hi = max(m + s for m, s in ms)
        ax.set_ylim(lo - 0.1 * (hi - lo + 1e-9), hi + 0.1 * (hi - lo + 1e-9))
        ax.set_title(f"{w}: {title} ({label})")
        ax.set_ylabel("sum of per-preference medians")
        ax.tick_params(axis="x", rotation=30)
        eligible = [c for c in conds if c != "regret"]
        best, means, ties = best_with_ties(data, experiment, w, eligible, "sum_median", True, tests, lines)
        if header is None:
            header = names
            lines.append(f"\n## {title.capitalize()}: sum of per-preference median rewards (mean ± sd over runs)\n")
            lines.append("Highest is best (the paper's criterion)" + (", regret aside (it needs the optimum)"
                         if experiment == "robustness" else "") + ". `ties`: conditions whose runs do not differ "
                         "from the best's (paired Wilcoxon, Holm within the world).\n")
            lines.append("| world | " + " | ".join(header) + " | best | statistically tied with |")
            lines.append("| --- " * (len(header) + 3) + "|")
        cells = " | ".join(f"{m:.2f} ± {s:.2f}" for m, s in ms)
        lines.append(f"| {w} | {cells} | {best.split('-phi-')[0]} | "
                     f"{', '.join(t.split('-phi-')[0] for t in ties) or 'none'} |")
    save(fig, out, name)


def distance_figures(data, out, label, lines, tests):
    worlds = [w for w in data.worlds if data.conditions("distance", w)]
    fig, axes = plt.subplots(1, len(worlds), figsize=(5.2 * len(worlds), 4.2), squeeze=False)
    best_of = {}
    lines.append("\n## Distance function: each distance over its own threshold grid\n")
    lines.append("Per distance, the threshold with the lowest mean loss; the grid is the paper's Euclidean grid "
                 "0.05 .. 0.50 scaled to the distance (docs/experiments.md). `twin`: thresholds whose runs are "
                 "exactly another's.\n")
    lines.append("| world | distance | best phi | mean loss ± sd | bootstrapping changes | sum of medians ± sd |")
    lines.append("| --- | --- | --- | --- | --- | --- |")
    for ax, w in zip(axes[0], worlds):
        conds = data.conditions("distance", w)
        by_distance = defaultdict(list)
        for c in conds:
            by_distance[c.split("-phi-")[0]].append(c)
        best_of[w] = []
        for d, cs in by_distance.items():
            ms = [mean_sd(data.run_values("distance", w, c, "mean_loss")) for c in cs]
            xs = np.arange(1, len(cs) + 1) + 0.06 * list(by_distance).index(d)
            ax.errorbar(xs, [m for m, _ in ms], yerr=[s for _, s in ms], marker="o", capsize=3, label=d)
            best = min(cs, key=lambda c: mean_sd(data.run_values("distance", w, c, "mean_loss"))[0])
            best_of[w].append(best)
            m, s = mean_sd(data.run_values("distance", w, best, "mean_loss"))
            sm, ss = mean_sd(data.run_values("distance", w, best, "sum_median"))
            lines.append(f"| {w} | {d} | {best.split('-phi-')[1]} | {m:.3f} ± {s:.3f} | "
                         f"{data.cells[('distance', w, best)]['bootstraps']['mean']:g} | {sm:.2f} ± {ss:.2f} |")
        ax.set_title(f"{w}: loss per threshold, per distance ({label})")
        ax.set_xlabel("threshold k of the grid (phi = 0.05 k, scaled to the distance)")
        ax.set_ylabel("mean loss per run")
        ax.legend(fontsize=8)
    save(fig, out, "distance")
    bar_sweep(data, "distance", lambda w: best_of[w], out, "distance_best", "distance function at its best phi",
              label, lines, tests)


# ---------------------------------------------------------------------------------------------
# Comparisons


def comparison_figures(data, experiment, out, label, lines, tests):
    worlds = [w for w in data.worlds if data.conditions(experiment, w)]
    for key, (column, ylabel, larger, per_change) in METRICS.items():
        fig, axes = plt.subplots(1, len(worlds), figsize=(5.4 * len(worlds), 4.4), squeeze=False)
        for ax, w in zip(axes[0], worlds):
            algos = [a for a in ALGOS if a in data.conditions(experiment, w)]
            for i, a in enumerate(algos):
                prefs = data.preferences(experiment, w, a)
                if per_change:
                    prefs = prefs[1:]
                ms = [mean_sd(data.pref_values(experiment, w, a, p, column)) for p in prefs]
                xs = np.array(prefs) + 1 + (i - len(algos) / 2) * 0.07
                ax.errorbar(xs, [m for m, _ in ms], yerr=[s for _, s in ms], marker="o", markersize=4, capsize=3,
                            label=a, color=COLOURS.get(a))
            ax.set_title(f"{w}, {experiment} ({label})")
            ax.set_xlabel("change to preference P_k" if per_change else "preference P_k")
            ax.set_ylabel(ylabel)
            ax.legend(fontsize=8)
        save(fig, out, f"{experiment}_{key}")
    comparison_tables(data, experiment, worlds, lines, tests)


def comparison_tables(data, experiment, worlds, lines, tests):
    lines.append(f"\n## {experiment.capitalize()} comparison\n")
    lines.append("Per preference, mean ± sd over runs; for each algorithm, `+` (RPB significantly better), `-` "
                 "(significantly worse) or `=` after the paired Wilcoxon test, Holm-corrected over the family "
                 "(this experiment, metric and scoring: every world, algorithm and preference). Loss: lower is better.\n")
    for key, (column, ylabel, larger, per_change) in METRICS.items():
        family = []
        for w in worlds:
            algos = [a for a in ALGOS if a in data.conditions(experiment, w)]
            prefs = data.preferences(experiment, w, "rpb")
            if per_change:
                prefs = prefs[1:]
            for a in algos:
                if a == "rpb":
                    continue
                for p in prefs:
                    x = data.pref_values(experiment, w, "rpb", p, column)
                    y = data.pref_values(experiment, w, a, p, column)
                    pv, r, diff = paired_test(x, y)
                    family.append({"experiment": experiment, "world": w, "metric": key, "scoring": "per preference",
                                   "a": "rpb", "b": a, "pref": p + 1, "n": len(x), "mean_a": mean_sd(x)[0],
                                   "mean_b": mean_sd(y)[0], "diff": diff, "p": pv, "r": r})
        adjusted = holm([t["p"] for t in family])
        for t, q in zip(family, adjusted):
            t["p_holm"] = q
            t["significant"] = int(q < ALPHA)
            better = (t["diff"] > 0) == larger
            t["verdict"] = "=" if not q < ALPHA else ("+" if better else "-")
        tests.extend(family)
        verdict = {(t["world"], t["b"], t["pref"]): t["verdict"] for t in family}
        lines.append(f"\n### {experiment}: {ylabel}\n")
        for w in worlds:
            algos = [a for a in ALGOS if a in data.conditions(experiment, w)]
            prefs = data.preferences(experiment, w, "rpb")
            if per_change:
                prefs = prefs[1:]
            lines.append(f"\n{w}:\n")
            lines.append("| " + ("change to " if per_change else "") + "P | " + " | ".join(algos) + " |")
            lines.append("| --- " * (len(algos) + 1) + "|")
            for p in prefs:
                cells = []
                for a in algos:
                    m, s = mean_sd(data.pref_values(experiment, w, a, p, column))
                    mark = "" if a == "rpb" else " " + verdict.get((w, a, p + 1), "")
                    cells.append(f"{m:.3f} ± {s:.3f}{mark}")
                lines.append(f"| P{p + 1} | " + " | ".join(cells) + " |")
            summary = []
            for a in algos:
                if a == "rpb":
                    continue
                marks = [verdict.get((w, a, p + 1), "") for p in prefs]
                summary.append(f"{a}: RPB better on {marks.count('+')}, worse on {marks.count('-')}, "
                               f"tied on {marks.count('=')} of {len(prefs)}")
            lines.append("\n" + "; ".join(summary) + ".")
    run_level_table(data, experiment, worlds, lines, tests)
    quality_table(data, experiment, worlds, lines)


def run_level_table(data, experiment, worlds, lines, tests):
    lines.append(f"\n### {experiment}: per run, averaged over the preferences (paired Wilcoxon, Holm over the table)\n")
    lines.append("| world | algorithm | online reward | online loss | greedy reward | greedy loss | bootstraps |")
    lines.append("| --- | --- | --- | --- | --- | --- | --- |")
    columns = [("mean_gamma_c", True), ("mean_loss", False), ("mean_greedy_end", True), ("mean_greedy_loss", False)]
    family = []
    for w in worlds:
        for a in ALGOS:
            if a == "rpb" or a not in data.conditions(experiment, w):
                continue
            for col, larger in columns:
                x = data.run_values(experiment, w, "rpb", col)
                y = data.run_values(experiment, w, a, col)
                pv, r, diff = paired_test(x, y)
                family.append({"experiment": experiment, "world": w, "metric": col, "scoring": "run", "a": "rpb",
                               "b": a, "pref": "", "n": len(x), "mean_a": mean_sd(x)[0], "mean_b": mean_sd(y)[0],
                               "diff": diff, "p": pv, "r": r, "larger": larger})
    for t, q in zip(family, holm([t["p"] for t in family])):
        t["p_holm"] = q
        t["significant"] = int(q < ALPHA)
        t["verdict"] = "=" if not q < ALPHA else ("+" if (t["diff"] > 0) == t.pop("larger") else "-")
        t.pop("larger", None)
    tests.extend(family)
    found = {(t["world"], t["b"], t["metric"]): t for t in family}
    for w in worlds:
        for a in ALGOS:
            if a not in data.conditions(experiment, w):
                continue
            cells = []
            for col, _ in columns:
                m, s = mean_sd(data.run_values(experiment, w, a, col))
                t = found.get((w, a, col))
                mark = "" if t is None else f" {t['verdict']} (p {t['p_holm']:.2g}, r {t['r']:+.2f})"
                cells.append(f"{m:.3f} ± {s:.3f}{mark}")
            boots = data.cells[(experiment, w, a)]["bootstraps"]
            lines.append(f"| {w} | {a} | " + " | ".join(cells) + f" | {boots['mean']:g} of {boots['changes']} |")


def quality_table(data, experiment, worlds, lines):
    lines.append(f"\n### {experiment}: coverage-set quality against the exact CCS (mean ± sd over runs)\n")
    lines.append("| world | algorithm | hypervolume (exact) | expected utility (exact) | max utility loss | cardinality |")
    lines.append("| --- | --- | --- | --- | --- | --- |")
    for w in worlds:
        for a in ALGOS:
            rows = [r for r in data.run_index[(experiment, w, a)] if r["hypervolume"]]
            if not rows:
                continue
            f = lambda k: mean_sd([num(r[k]) for r in rows])  # noqa: E731
            hv, thv, eu, teu = f("hypervolume"), f("true_hypervolume"), f("expected_utility"), f("true_expected_utility")
            lines.append(f"| {w} | {a} | {hv[0]:.4g} ({thv[0]:.4g}) | {eu[0]:.3f} ± {eu[1]:.3f} ({teu[0]:.3f}) | "
                         f"{f('max_utility_loss')[0]:.3f} ± {f('max_utility_loss')[1]:.3f} | "
                         f"{f('cardinality')[0]:.2f} |")


def baselines_figure(data, out, label, lines, tests):
    worlds = [w for w in data.worlds if data.conditions("baselines", w)]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), squeeze=False)
    lines.append("\n## SQ-L re-initialised at each change vs keeping its policy (uniformly sampled preferences)\n")
    lines.append("Each run draws its own nine preferences uniformly from the simplex; paired Wilcoxon per world, "
                 "Holm over the table. The paper: no significant difference.\n")
    inits = {r["init"] for w in worlds for r in data.run_index[("baselines", w, "sql")]}
    lines.append(f"| world | measure | sql (re-initialised: {', '.join(sorted(inits))}) | sql-keep | p (Holm) | r |")
    lines.append("| --- | --- | --- | --- | --- | --- |")
    family = []
    for col_i, (col, title) in enumerate([("mean_gamma_c", "average reward (online)"), ("mean_loss", "loss (online)")]):
        ax = axes[0][col_i]
        for i, a in enumerate(["sql", "sql-keep"]):
            ms = [mean_sd(data.run_values("baselines", w, a, col)) for w in worlds]
            ax.bar(np.arange(len(worlds)) + 0.38 * i, [m for m, _ in ms], width=0.38, yerr=[s for _, s in ms],
                   capsize=4, label=a, color=COLOURS[a])
        ax.set_xticks(np.arange(len(worlds)) + 0.19, worlds)
        ax.set_title(f"{title} ({label})")
        ax.legend(fontsize=8)
        for w in worlds:
            x, y = data.run_values("baselines", w, "sql", col), data.run_values("baselines", w, "sql-keep", col)
            pv, r, diff = paired_test(x, y)
            family.append({"experiment": "baselines", "world": w, "metric": col, "scoring": "run", "a": "sql",
                           "b": "sql-keep", "pref": "", "n": len(x), "mean_a": mean_sd(x)[0],
                           "mean_b": mean_sd(y)[0], "diff": diff, "p": pv, "r": r})
    for t, q in zip(family, holm([t["p"] for t in family])):
        t["p_holm"], t["significant"] = q, int(q < ALPHA)
        x = data.run_values("baselines", t["world"], "sql", t["metric"])
        y = data.run_values("baselines", t["world"], "sql-keep", t["metric"])
        (mx, sx), (my, sy) = mean_sd(x), mean_sd(y)
        lines.append(f"| {t['world']} | {t['metric']} | {mx:.3f} ± {sx:.3f} | {my:.3f} ± {sy:.3f} | "
                     f"{q:.3g}{' *' if q < ALPHA else ''} | {t['r']:+.2f} |")
    tests.extend(family)
    save(fig, out, "baselines")


def init_figure(data, out, label, lines):
    worlds = [w for w in data.worlds if data.conditions("init", w)]
    inits = ["optimistic", "zero", "random", "random-bounds"]
    fig, axes = plt.subplots(2, len(worlds), figsize=(5.6 * len(worlds), 8), squeeze=False)
    lines.append("\n## Sensitivity to initial values (average reward of the last 50 episodes, online; mean ± sd)\n")
    lines.append("| world | setting | algorithm | " + " | ".join(inits) + " |")
    lines.append("| --- " * (len(inits) + 3) + "|")
    for col, w in enumerate(worlds):
        for row, setting in enumerate(["stationary", "nonstationary"]):
            ax = axes[row][col]
            algos = [a for a in ALGOS if f"{setting}-{a}-optimistic" in data.conditions("init", w)]
            for i, init in enumerate(inits):
                ms = [mean_sd(data.run_values("init", w, f"{setting}-{a}-{init}", "mean_gamma_c")) for a in algos]
                ax.bar(np.arange(len(algos)) + 0.2 * i, [m for m, _ in ms], width=0.2, yerr=[s for _, s in ms],
                       capsize=2, label=init)
            ax.set_xticks(np.arange(len(algos)) + 0.3, algos)
            ax.set_title(f"{w}, {setting} ({label})")
            ax.set_ylabel("average reward (online)")
            ax.legend(fontsize=7)
            for a in algos:
                cells = []
                for init in inits:
                    m, s = mean_sd(data.run_values("init", w, f"{setting}-{a}-{init}", "mean_gamma_c"))
                    g, _ = mean_sd(data.run_values("init", w, f"{setting}-{a}-{init}", "mean_greedy_end"))
                    cells.append(f"{m:.3f} ± {s:.3f} (greedy {g:.3f})")
                lines.append(f"| {w} | {setting} | {a} | " + " | ".join(cells) + " |")
    save(fig, out, "init")


def write_stats(tests, path):
    fields = ["experiment", "world", "metric", "scoring", "a", "b", "pref", "n", "mean_a", "mean_b", "diff", "p",
              "p_holm", "r", "significant", "verdict"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for t in tests:
            w.writerow(t)


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        print(__doc__)
        sys.exit(2)
    folder = args[0]
    label = args[args.index("--label") + 1] if "--label" in args else os.path.basename(os.path.normpath(folder))
    for name in ("results.json", "runs.csv", "prefs.csv"):
        if not os.path.exists(os.path.join(folder, name)):
            sys.exit(f"plot.py: {folder} has no {name} (is the experiment finished or merged?)")
    data = Data(folder)
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    lines = [f"# Tables of {folder}", "",
             f"Configuration `{data.plan['config']}`, backend `{data.plan['backend']}`, scale `{data.plan['scale']}`, "
             f"seed {data.plan['seed']}."]
    tests = []
    if data.has("phi"):
        phi_figure(data, out, label, lines, tests)
    if data.has("robustness"):
        bar_sweep(data, "robustness", lambda w: data.conditions("robustness", w), out, "robustness",
                  "robustness metric", label, lines, tests)
    if data.has("distance"):
        distance_figures(data, out, label, lines, tests)
    for experiment in ("stationary", "nonstationary"):
        if data.has(experiment):
            comparison_figures(data, experiment, out, label, lines, tests)
    if data.has("baselines"):
        baselines_figure(data, out, label, lines, tests)
    if data.has("init"):
        init_figure(data, out, label, lines)
    with open(os.path.join(out, "tables.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    write_stats(tests, os.path.join(out, "stats.csv"))
    print(f"wrote {out}/ (figures, tables.md, stats.csv)")


if __name__ == "__main__":
    main()
