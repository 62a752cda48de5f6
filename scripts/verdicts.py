#!/usr/bin/python3
"""The paper's claims, judged on one `rpb experiment all` folder, under one multiple-comparison policy.

Usage: /usr/bin/python3 scripts/verdicts.py DIR [--controls INIT_DIR] [--held-out PHI_DIR] [--out FILE.md]
                                          [--json FILE.json]

Reads DIR/results.json and DIR/runs.csv only (the committed records; no per-preference file), and,
with --controls, the runs.csv of an `rpb experiment init` folder of the same configuration, whose
sql-keep runs (SQ-L keeping its policy across changes) are the control for bootstrapping; with
--held-out, the runs.csv of a phi sweep of the same configuration on other seeds, on which the phi
chosen on DIR's sweep (the lowest mean loss) is tested against the paper's (its own family).

The policy (docs/RESULTS.md, "How the claims are judged"), used for every test:
- Every test is on the run-level measures of runs.csv, paired by run (the seeds are checked).
  A difference is the two-sided Wilcoxon signed-rank test of scripts/plot.py; an equivalence
  ("comparable", "similar", "no difference") is the two one-sided Wilcoxon signed-rank tests
  (TOST) of the paired differences against the world's margin MARGINS, fixed before any
  equivalence test was computed (scripts/verdicts.json); its p is the larger of the two one-sided p.
- One family per experiment of a folder (phi, robustness, distance, stationary, nonstationary,
  baselines, and the controls folder's init): every test that this script makes on that
  experiment, of every world, comparison, metric and scoring (online and greedy), differences and
  equivalences together, Holm-corrected at ALPHA. The family sizes are printed with the tables.
- A claim is judged per world and holds when it holds in every world; "partly" names the worlds
  where it does. "not testable" marks a world where the conditions compared gave identical runs.

Writes Markdown: the claims with their verdicts and evidence, the controls, the families, and
every test (so each number can be found again); --json writes the same as data.
Needs Debian's python3-numpy and python3-scipy (through plot.py).
"""
import csv
import json
import math
import os
import sys
from collections import defaultdict

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import ALPHA, holm, paired_test  # noqa: E402

# What varies by world is data (scripts/verdicts.json, its "about" says what each field is): the
# equivalence margins in units of the scalarised return, fixed before any equivalence test was
# computed, and the worlds of the paper's "higher thresholds give a significantly higher loss".
WORLD_DATA = json.load(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "verdicts.json")))
MARGINS = WORLD_DATA["margins"]
HIGHER_PHI_WORSE = WORLD_DATA["higher_phi_worse"]
COLUMNS = {("reward", "online"): "mean_gamma_c", ("loss", "online"): "mean_loss",
           ("reward", "greedy"): "mean_greedy_end", ("loss", "greedy"): "mean_greedy_loss"}
LARGER_IS_BETTER = {"mean_gamma_c": True, "mean_greedy_end": True, "sum_median": True, "mean_loss": False,
                    "mean_greedy_loss": False}


class InputError(Exception):
    """A folder that cannot be judged: the message is the one line to print."""


def num(x):
    return float(x) if x not in ("", None) else float("nan")


def fmt_p(p):
    """Two significant digits."""
    return "nan" if math.isnan(p) else f"{p:.2g}"


def tost(a, b, margin):
    """Equivalence of paired samples within ±margin: the larger p of the one-sided Wilcoxon signed-rank
    tests of (a − b) + margin > 0 and (a − b) − margin < 0 (zero differences dropped, as in paired_test)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    d = d[~np.isnan(d)]
    ps = []
    for shifted, alternative in ((d + margin, "greater"), (d - margin, "less")):
        nonzero = shifted[shifted != 0]
        ps.append(1.0 if len(nonzero) == 0 else
                  float(stats.wilcoxon(nonzero, zero_method="wilcox", alternative=alternative).pvalue))
    return max(ps)


class Folder:
    """One experiment folder's runs: {(experiment, world, condition): [(run, seed, row)]} in run order."""

    def __init__(self, d, need_results=True):
        self.path = d
        runs_csv = os.path.join(d, "runs.csv")
        try:
            with open(runs_csv, newline="") as f:
                rows = list(csv.DictReader(f))
            self.results = json.load(open(os.path.join(d, "results.json"))) if need_results else {}
        except OSError as e:
            raise InputError(f"cannot read {e.filename}: {e.strerror}") from e
        except ValueError as e:
            raise InputError(f"{d}/results.json is not JSON: {e}") from e
        need = {"experiment", "world", "condition", "run", "seed"}
        if not rows or not need <= set(rows[0]):
            raise InputError(f"{runs_csv} is no runs.csv of rpb experiment (it needs the columns "
                             f"{', '.join(sorted(need))})")
        self.runs = defaultdict(list)
        for line, r in enumerate(rows, start=2):
            try:
                self.runs[(r["experiment"], r["world"], r["condition"])].append((int(r["run"]), r["seed"], r))
            except ValueError:
                raise InputError(f"{runs_csv}:{line}: run must be an integer") from None
        for k in self.runs:
            self.runs[k].sort(key=lambda t: t[0])
        self.cells = {(c["experiment"], c["world"], c["condition"]): c for c in self.results.get("cells", [])}
        self.plan = self.results.get("plan", {})
        self.worlds = self.plan.get("worlds") or list(dict.fromkeys(k[1] for k in self.runs))

    def has(self, experiment, world, condition):
        return (experiment, world, condition) in self.runs

    def values(self, experiment, world, condition, column):
        return [num(r[column]) for _, _, r in self.runs[(experiment, world, condition)]]

    def seeds(self, experiment, world, condition):
        return [(k, s) for k, s, _ in self.runs[(experiment, world, condition)]]

    def conditions(self, experiment, world):
        return [k[2] for k in self.runs if k[0] == experiment and k[1] == world]


class Family:
    """The tests of one experiment, Holm-corrected together once every test is in (adjust)."""

    def __init__(self, name, folder, experiment):
        self.name, self.folder, self.experiment, self.tests, self.cache = name, folder, experiment, [], {}

    def _pair(self, world, a, b, column):
        f = self.folder
        for c in (a, b):
            if not f.has(self.experiment, world, c):
                return None
        if f.seeds(self.experiment, world, a) != f.seeds(self.experiment, world, b):
            raise InputError(f"{self.experiment} {world}: {a} and {b} do not meet the same seeds, "
                             "so they are not paired")
        return f.values(self.experiment, world, a, column), f.values(self.experiment, world, b, column)

    def test(self, kind, world, a, b, column):
        """A difference ("diff") or equivalence ("equiv") test of condition a against b on column, or None
        where either has no runs. The same test asked twice is made once."""
        key = (kind, world, a, b, column)
        if key in self.cache:
            return self.cache[key]
        pair = self._pair(world, a, b, column)
        t = None
        if pair is not None:
            xs, ys = pair
            p, r, diff = paired_test(xs, ys)
            t = {"family": self.name, "kind": kind, "world": world, "a": a, "b": b, "column": column,
                 "n": len(xs), "mean_a": float(np.nanmean(xs)), "mean_b": float(np.nanmean(ys)), "diff": diff,
                 "r": r, "identical": xs == ys}
            if kind == "diff":
                t["p"] = p
            else:
                if world not in MARGINS:
                    raise InputError(f"{world} has no equivalence margin in scripts/verdicts.json")
                t["margin"] = MARGINS[world]
                t["p"] = tost(xs, ys, MARGINS[world])
            self.tests.append(t)
        self.cache[key] = t
        return t

    def adjust(self):
        for t, q in zip(self.tests, holm([t["p"] for t in self.tests])):
            t["p_holm"] = q


def significant(t):
    return t is not None and t["p_holm"] < ALPHA


def sign(t):
    """+1 where a is significantly better than b (by the column's direction), −1 worse, 0 not separated."""
    if not significant(t):
        return 0
    return 1 if (t["diff"] > 0) == LARGER_IS_BETTER[t["column"]] else -1


def said(t, names=("RPB", None)):
    a = names[0] or t["a"]
    b = names[1] or t["b"]
    if t["kind"] == "equiv":
        return (f"{a} {t['mean_a']:.3g} vs {b} {t['mean_b']:.3g}, diff {t['diff']:+.3g}, equivalence within "
                f"±{t['margin']:g}: Holm p {fmt_p(t['p_holm'])}")
    return f"{a} {t['mean_a']:.3g} vs {b} {t['mean_b']:.3g} (r {t['r']:+.2f}, Holm p {fmt_p(t['p_holm'])})"


class Judge:
    """Claims, each a rule per world evaluated after every family is adjusted."""

    def __init__(self, folder, controls=None):
        self.f = folder
        self.families = {}
        self.claims = []
        self.controls_folder = controls

    def family(self, experiment, folder=None, name=None):
        name = name or experiment
        if name not in self.families:
            self.families[name] = Family(name, folder or self.f, experiment)
        return self.families[name]

    def claim(self, text, rule, per_world, scorings=("online",), existential=False, joint=None):
        """per_world(world, scoring) -> a function of no arguments giving (ok, evidence) once the families are
        adjusted, or None (no data). ok: True, False, or None (not testable). joint, where given, takes
        {world: (ok, evidence)} and gives the verdict of a claim about the worlds together."""
        pending = {s: {w: per_world(w, s) for w in self.f.worlds} for s in scorings}
        self.claims.append({"claim": text, "rule": rule, "pending": pending, "existential": existential,
                            "joint": joint})

    def judge(self):
        for fam in self.families.values():
            fam.adjust()
        out = []
        for c in self.claims:
            row = {"claim": c["claim"], "rule": c["rule"], "verdicts": {}, "evidence": {}}
            for scoring, per in c["pending"].items():
                results = {w: fn() for w, fn in per.items() if fn is not None}
                results = {w: r for w, r in results.items() if r is not None}
                row["evidence"][scoring] = {w: e for w, (_, e) in results.items()}
                row["verdicts"][scoring] = (c["joint"](results) if c["joint"] and results else
                                            verdict(results, c["existential"]))
            out.append(row)
        return out


def verdict(results, existential):
    if not results:
        return "no data"
    yes = [w for w, (ok, _) in results.items() if ok is True]
    no = [w for w, (ok, _) in results.items() if ok is False]
    untestable = [w for w, (ok, _) in results.items() if ok is None]
    if existential:
        return f"holds ({', '.join(yes)})" if yes else ("not testable" if untestable and not no else "not found")
    if len(untestable) == len(results):
        return "not testable"
    if len(yes) == len(results):
        return "holds"
    parts = []
    if yes:
        parts.append("holds in " + ", ".join(yes))
    if untestable:
        parts.append("not testable in " + ", ".join(untestable))
    if not parts:
        return "does not hold"
    return "partly: " + "; ".join(parts)


def paper_phi(f, world):
    """The paper's threshold for the world: the robustness sweep runs at it, and so do the paper
    configuration's comparisons."""
    for key in (("robustness", world, "stability"), ("stationary", world, "rpb"), ("nonstationary", world, "rpb")):
        c = f.cells.get(key)
        if c and "rpb" in c and (key[0] == "robustness" or f.plan.get("config") == "paper"):
            return c["rpb"]["phi"]
    return None


def phi_name(phi):
    return f"phi-{phi:.2f}"


def tied_or(test, tied, worse):
    """Whether a condition holds against the best (not significantly different), and how, with its Holm p."""
    ok = not significant(test)
    return ok, f"{tied if ok else worse} (Holm p {fmt_p(test['p_holm'])})"


def best_against_rest(fam, world, conds, column):
    """The condition with the best mean, and its test against every other condition."""
    f = fam.folder
    means = {c: float(np.nanmean(f.values(fam.experiment, world, c, column))) for c in conds}
    best = (max if LARGER_IS_BETTER[column] else min)(conds, key=lambda c: means[c])
    return best, means, {c: fam.test("diff", world, best, c, column) for c in conds if c != best}


def all_identical(f, experiment, world, conds, column):
    values = [tuple(f.values(experiment, world, c, column)) for c in conds]
    return len(set(values)) == 1


def sweep_claims(j):
    f = j.f
    phi = j.family("phi")

    def phi_best(w, _s):
        paper = paper_phi(f, w)
        conds = f.conditions("phi", w)
        if paper is None or phi_name(paper) not in conds:
            return None
        best, means, tests = best_against_rest(phi, w, conds, "mean_loss")
        name = phi_name(paper)

        def result():
            if name == best:
                return True, f"{paper:g} is the best (loss {means[best]:.3g})"
            ok, how = tied_or(tests[name], "tied with it", "significantly worse")
            return ok, f"best {best[4:]} (loss {means[best]:.3g}); {paper:g} {means[name]:.3g}, {how}"
        return result

    j.claim("φ: the paper's threshold (0.25 on SAR, 0.15 on DST and RG) has the lowest loss",
            "the paper's φ has the lowest mean loss, or is not significantly worse than the lowest", phi_best)

    def phi_higher(w, _s):
        paper = paper_phi(f, w)
        if w not in HIGHER_PHI_WORSE or paper is None:
            return None
        higher = [c for c in f.conditions("phi", w) if float(c[4:]) > paper + 1e-9]
        tests = {c: phi.test("diff", w, phi_name(paper), c, "mean_loss") for c in higher}
        if not tests:
            return None

        def result():
            worse = [c[4:] for c, t in tests.items() if sign(t) == 1]
            rest = [f"{c[4:]} ({t['mean_b']:.3g}, Holm p {fmt_p(t['p_holm'])})"
                    for c, t in tests.items() if sign(t) != 1]
            ok = len(worse) == len(tests)
            return ok, (f"loss at {paper:g}: {tests[higher[0]]['mean_a']:.3g}; significantly higher at "
                        f"{', '.join(worse) or 'none'}; not higher at {', '.join(rest) or 'none'}")
        return result

    def phi_good(w, _s):
        conds = f.conditions("phi", w)
        if not conds:
            return None
        best, means, tests = best_against_rest(phi, w, conds, "mean_loss")

        def result():
            good = [best] + [c for c, t in tests.items() if not significant(t)]
            return good, f"best {best[4:]}; best or tied: {', '.join(sorted(c[4:] for c in good))}"
        return result

    def one_fits_none(results):
        common = set.intersection(*(set(good) for good, _ in results.values()))
        if len(results) < 2:
            return "not testable"
        return ("holds" if not common else
                f"does not hold: {', '.join(sorted(c[4:] for c in common))} best or tied in every world")

    j.claim("φ: no one threshold fits every world",
            "no φ is the best or not significantly worse than the best in every world", phi_good, joint=one_fits_none)

    j.claim("φ on SAR: thresholds above 0.25 give a significantly higher loss",
            "each φ above 0.25 has a loss significantly above 0.25's", phi_higher)

    def metric(w, _s, regret):
        conds = f.conditions("robustness", w)
        if not conds or (not regret and "regret" in conds and len(conds) < 2):
            return None
        pool = conds if regret else [c for c in conds if c != "regret"]
        target = "regret" if regret else "stability"
        if target not in pool:
            return None
        fam = j.family("robustness")
        best, means, tests = best_against_rest(fam, w, pool, "sum_median")
        same = all_identical(f, "robustness", w, pool, "sum_median")

        def result():
            if same:
                n = len(f.values("robustness", w, best, "sum_median"))
                return None, f"every metric gives the same sum of medians in all {n} runs"
            if target == best:
                return True, f"{target} best ({means[best]:.4g})"
            ok, how = tied_or(tests[target], "tied", "significantly lower")
            return ok, f"best {best} ({means[best]:.4g}); {target} {means[target]:.4g}, {how}"
        return result

    j.claim("Robustness: regret gives the best reward of the five metrics",
            "regret has the highest mean sum of medians, or is not significantly below it",
            lambda w, s: metric(w, s, True))
    j.claim("Robustness: stability is the best of the other four",
            "stability highest among stability, iod, cv, entropy, or not significantly below it",
            lambda w, s: metric(w, s, False))

    def distance(w, _s):
        conds = f.conditions("distance", w)
        if not conds:
            return None
        by = defaultdict(list)
        for c in conds:
            by[c.split("-phi-")[0]].append(c)
        if "euclidean" not in by:
            return None
        best_of = {d: min(cs, key=lambda c: np.nanmean(f.values("distance", w, c, "mean_loss")))
                   for d, cs in by.items()}
        fam = j.family("distance")
        means = {c: float(np.nanmean(f.values("distance", w, c, "sum_median"))) for c in best_of.values()}
        euclid = best_of["euclidean"]
        tests = {d: fam.test("diff", w, euclid, c, "sum_median") for d, c in best_of.items() if d != "euclidean"}

        def result():
            same = [d for d, t in tests.items() if t["identical"]]
            below = [d for d, t in tests.items() if sign(t) == 1]
            above = [d for d, t in tests.items() if sign(t) == -1]
            tied = [d for d, t in tests.items() if sign(t) == 0 and not t["identical"]]
            text = (f"Euclidean (at φ {euclid.split('-phi-')[1]}) {means[euclid]:.4g}; the same sum of medians in "
                    f"every run as "
                    f"{', '.join(same) or 'none'}; significantly above {', '.join(below) or 'none'}; "
                    f"tied with {', '.join(tied) or 'none'}; below {', '.join(above) or 'none'}")
            if above:
                return False, text
            if same and not below:
                return None, text
            return (None if same else True), text
        return result

    j.claim("Distance: Euclidean is the best of the four",
            "at each distance's lowest-loss threshold, Euclidean's sum of medians is not significantly below "
            "another's; not testable against a distance that gave the same runs", distance)

    def never_hands_over(w, s):
        paper = paper_phi(f, w)
        if paper is None or "phi-0.50" not in f.conditions("phi", w) or phi_name(paper) == "phi-0.50":
            return None
        column = COLUMNS[("loss", s)]
        t = phi.test("diff", w, phi_name(paper), "phi-0.50", column)
        return lambda: (sign(t) == 1, said(t, (f"φ {paper:g}", "φ 0.50 (never hands over)")))

    j.claim("Control: RPB at the paper's φ has a lower loss than at φ 0.50, where it never hands over a policy",
            "the paper's φ significantly below φ 0.50 (loss)", never_hands_over, scorings=("online", "greedy"))


def versus(j, experiment, other, metric, want, scoring, world):
    """RPB against other: want 'better', 'worse' or 'equivalent'."""
    fam = j.family(experiment)
    column = COLUMNS[(metric, scoring)]
    d = fam.test("diff", world, "rpb", other, column)
    e = fam.test("equiv", world, "rpb", other, column) if want == "equivalent" else None
    if d is None:
        return None

    def result():
        if want == "equivalent":
            return significant(e), said(e) + f"; difference Holm p {fmt_p(d['p_holm'])}"
        return sign(d) == (1 if want == "better" else -1), said(d)
    return result


def comparison_claims(j):
    both = ("online", "greedy")
    for exp, label in (("stationary", "Stationary"), ("nonstationary", "Non-stationary")):
        if not any(k[0] == exp for k in j.f.runs):
            continue
        v = (lambda other, metric, want, e=exp: lambda w, s: versus(j, e, other, metric, want, s, w))
        if exp == "stationary":
            j.claim("Stationary: OLS reaches a higher reward than RPB", "OLS significantly above RPB",
                    v("ols", "reward", "worse"), both)
            j.claim("Stationary: TLO reaches a higher reward than RPB", "TLO significantly above RPB",
                    v("tlo", "reward", "worse"), both)
            for other in ("ols", "tlo"):
                j.claim(f"Stationary: RPB's reward comparable to {other.upper()}'s", "equivalent (TOST)",
                        v(other, "reward", "equivalent"), both)
            j.claim("Stationary: RPB's reward similar to RFPB's", "equivalent (TOST)",
                    v("rfpb", "reward", "equivalent"), both)
            j.claim("Stationary: RPB's reward above SQ-L's", "RPB significantly above SQ-L",
                    v("sql", "reward", "better"), both)
            for other in ("ols", "tlo"):
                j.claim(f"Stationary: RPB's loss comparable to {other.upper()}'s", "equivalent (TOST)",
                        v(other, "loss", "equivalent"), both)
            j.claim("Stationary: RPB's loss below SQ-L's", "RPB's loss significantly below SQ-L's",
                    v("sql", "loss", "better"), both)
        else:
            j.claim("Non-stationary: RPB's reward comparable to RFPB's", "equivalent (TOST)",
                    v("rfpb", "reward", "equivalent"), both)
            for other in ("ols", "tlo", "sql"):
                j.claim(f"Non-stationary: RPB's reward above {name(other)}'s", f"RPB significantly above {name(other)}",
                        v(other, "reward", "better"), both)
            side_claims(j, exp, both)
            for other in ("ols", "tlo", "sql"):
                j.claim(f"Non-stationary: RPB's loss below {name(other)}'s",
                        f"RPB's loss significantly below {name(other)}'s", v(other, "loss", "better"), both)


def name(algorithm):
    return {"sql": "SQ-L", "sql-keep": "SQ-L-keep"}.get(algorithm, algorithm.upper())


def side_claims(j, exp, scorings):
    fam = j.family(exp)

    def below_sql(w, s):
        tests = [fam.test("diff", w, a, "sql", COLUMNS[("reward", s)]) for a in ("ols", "tlo")]
        if None in tests:
            return None
        return lambda: (any(sign(t) == -1 for t in tests), "; ".join(said(t, (name(t["a"]), "SQ-L")) for t in tests))

    j.claim("Non-stationary: OLS and TLO are below SQ-L in some situations (reward)",
            "OLS or TLO significantly below SQ-L in at least one world (run level)", below_sql, scorings,
            existential=True)

    def loss_like_sql(w, s):
        column = COLUMNS[("loss", s)]
        pairs = [(fam.test("equiv", w, a, "sql", column), fam.test("diff", w, a, "sql", column))
                 for a in ("ols", "tlo")]
        if any(e is None for e, _ in pairs):
            return None
        return lambda: (all(significant(e) for e, _ in pairs),
                        "; ".join(said(e, (name(e["a"]), "SQ-L")) + f"; difference Holm p {fmt_p(d['p_holm'])}"
                                  for e, d in pairs))

    j.claim("Non-stationary: OLS's and TLO's loss not different from SQ-L's",
            "both equivalent to SQ-L (TOST)", loss_like_sql, scorings)


def baselines_claim(j):
    fam = j.family("baselines")

    def rule(w, _s):
        e = fam.test("equiv", w, "sql", "sql-keep", "mean_gamma_c")
        d = fam.test("diff", w, "sql", "sql-keep", "mean_gamma_c")
        if e is None:
            return None
        return lambda: (significant(e), said(e, ("SQ-L", "SQ-L-keep")) + f"; difference Holm p {fmt_p(d['p_holm'])}")

    if any(k[0] == "baselines" for k in j.f.runs):
        j.claim("SQ-L re-initialised at each change and SQ-L keeping its policy do not differ (uniform preferences)",
                "equivalent (TOST, online reward)", rule)


def held_out_claim(j, held):
    """The phi chosen on this folder's sweep against the paper's phi, on the held-out folder's runs."""
    fam = j.family("phi", held, name="phi (held-out)")
    f = j.f
    for w in f.worlds:
        mine = {s for c in f.conditions("phi", w) for _, s in f.seeds("phi", w, c)}
        theirs = {s for c in held.conditions("phi", w) for _, s in held.seeds("phi", w, c)}
        if mine & theirs:
            raise InputError(f"{held.path} shares seeds with {f.path} in {w}: it holds no held-out runs")

    def rule(w, _s):
        paper = paper_phi(f, w)
        conds = f.conditions("phi", w)
        if paper is None or not conds or phi_name(paper) not in held.conditions("phi", w):
            return None
        chosen = min(conds, key=lambda c: np.nanmean(f.values("phi", w, c, "mean_loss")))
        if chosen == phi_name(paper):
            n = len(held.values("phi", w, chosen, "mean_loss"))
            return lambda: (True, f"the paper's {paper:g} is the choice; nothing to test ({n} held-out runs)")
        t = fam.test("diff", w, chosen, phi_name(paper), "mean_loss")
        if t is None:
            return None
        return lambda: (sign(t) != 1, f"chosen {chosen[4:]}: held-out loss {t['mean_a']:.3g} vs the paper's "
                        f"{paper:g} {t['mean_b']:.3g} ({t['n']} runs, r {t['r']:+.2f}, Holm p {fmt_p(t['p_holm'])})")

    j.claim("φ on held-out seeds: the paper's φ is not worse than the φ chosen on the sweep's own runs",
            "the paper's φ not significantly above the chosen φ in loss, on runs of other seeds", rule)


def control_tests(j):
    """RPB against the controls of bootstrapping, per world, experiment, metric and scoring: the
    comparisons' own sql-keep and rpb-never (RPB with phi above every change) where the folder has
    them (in the comparison's family), and sql-keep in the controls folder (its own family)."""
    rows = []
    for w in j.f.worlds:
        for exp in ("stationary", "nonstationary"):
            for control in ("sql-keep", "rpb-never"):
                for (metric, scoring), column in COLUMNS.items():
                    t = j.family(exp).test("diff", w, "rpb", control, column)
                    if t is not None:
                        rows.append((w, exp, metric, scoring, t))
    c = j.controls_folder
    if c is None:
        return rows
    init = "random" if j.f.plan.get("config") == "paper" else "optimistic"
    fam = j.family("init", c, name="init (controls)")
    for w in j.f.worlds:
        for exp in ("stationary", "nonstationary"):
            for (metric, scoring), column in COLUMNS.items():
                t = fam.test("diff", w, f"{exp}-rpb-{init}", f"{exp}-sql-keep-{init}", column)
                if t is not None:
                    rows.append((w, exp, metric, scoring, t))
    return rows


def repeated_runs(f):
    """Per world: (distance conditions, those whose every run repeats a phi condition's or an earlier
    distance condition's run of the same seed, the runs, the runs that repeat nothing). Runs are equal
    when every measure of runs.csv is (docs/RESULTS.md, "Time")."""
    measures = ("mean_loss", "sum_median", "mean_gamma_c", "mean_greedy_end", "mean_greedy_loss")
    out = []
    for w in f.worlds:
        def runs_of(experiment, c):
            return tuple((seed, tuple(r.get(m) for m in measures)) for _, seed, r in f.runs[(experiment, w, c)])
        seen = {runs_of("phi", c) for c in f.conditions("phi", w)}
        conds = f.conditions("distance", w)
        repeats = runs = fresh = 0
        for c in conds:
            mine = runs_of("distance", c)
            runs += len(mine)
            if mine in seen:
                repeats += 1
            else:
                fresh += len(mine)
            seen.add(mine)
        if conds:
            out.append((w, len(conds), repeats, runs, fresh))
    return out


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        print(__doc__)
        sys.exit(2)

    def option(flag):
        if flag not in args:
            return None
        i = args.index(flag)
        if i + 1 >= len(args):
            sys.exit(f"verdicts.py: {flag} needs a value")
        return args[i + 1]

    try:
        f = Folder(args[0])
        controls = Folder(option("--controls"), need_results=False) if option("--controls") else None
        j = Judge(f, controls)
        sweep_claims(j)
        if option("--held-out"):
            held_out_claim(j, Folder(option("--held-out"), need_results=False))
        comparison_claims(j)
        baselines_claim(j)
        control_rows = control_tests(j)
        results = j.judge()
    except InputError as e:
        sys.exit(f"verdicts.py: {e}")
    text = markdown(args[0], f, j, results, control_rows, option("--controls"))
    out, js = option("--out"), option("--json")
    try:
        if out:
            write_whole(out, text)
        else:
            sys.stdout.write(text)
        if js:
            tests = [t for fam in j.families.values() for t in fam.tests]
            write_whole(js, json.dumps({"claims": results, "tests": tests}, indent=2) + "\n")
    except OSError as e:
        sys.exit(f"verdicts.py: cannot write {e.filename}: {e.strerror}")


def write_whole(path, text):
    """Write beside path and rename, so an existing file is never left half-written."""
    tmp = f"{path}.tmp{os.getpid()}"
    try:
        with open(tmp, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def markdown(path, f, j, results, control_rows, controls_path):
    lines = [f"# Claims of the paper judged on {path} (configuration {f.plan.get('config')}, "
             f"backend {f.plan.get('backend')})", "",
             "Run-level tests on runs.csv, paired by run; differences by the two-sided Wilcoxon signed-rank test, "
             "equivalences by TOST (two one-sided Wilcoxon signed-rank tests) within the margin "
             + ", ".join(f"{w} ±{m:g}" for w, m in MARGINS.items()) + "; Holm over each family below "
             f"(α = {ALPHA}). Online is the paper's scoring; greedy the evaluation at the end of each block.", "",
             "| claim | rule | online | greedy | " + " | ".join(f.worlds) + " |",
             "| --- | --- | --- | --- | " + " | ".join("---" for _ in f.worlds) + " |"]
    for c in results:
        greedy = c["verdicts"].get("greedy")
        lines.append(f"| {c['claim']} | {c['rule']} | **{c['verdicts']['online']}** | "
                     f"{'**' + greedy + '**' if greedy else '—'} | " +
                     " | ".join(c["evidence"]["online"].get(w, "") for w in f.worlds) + " |")
    lines += ["", "## The greedy evaluation's evidence", "", "| claim | greedy | " + " | ".join(f.worlds) + " |",
              "| --- | --- | " + " | ".join("---" for _ in f.worlds) + " |"]
    for c in results:
        if "greedy" in c["verdicts"]:
            lines.append(f"| {c['claim']} | **{c['verdicts']['greedy']}** | " +
                         " | ".join(c["evidence"]["greedy"].get(w, "") for w in f.worlds) + " |")
    if control_rows:
        lines += ["", "## Controls: RPB against keeping the policy (sql-keep) and never handing one over "
                  f"(rpb-never){f'; sql-keep of {controls_path}' if controls_path else ''}", "",
                  "| family | world | experiment | metric | scoring | RPB | control | value | RPB − it | r | p "
                  "| Holm p | RPB |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for w, exp, metric, scoring, t in control_rows:
            word = {1: "better", -1: "worse", 0: "not separated"}[sign(t)]
            control = t["b"].replace(f"{exp}-", "").rsplit("-", 1)[0] if t["family"].startswith("init") else t["b"]
            lines.append(f"| {t['family']} | {w} | {exp} | {metric} | {scoring} | {t['mean_a']:.4g} | {control} | "
                         f"{t['mean_b']:.4g} | {t['diff']:+.4g} | {t['r']:+.2f} | {fmt_p(t['p'])} | "
                         f"{fmt_p(t['p_holm'])} | {word} |")
    repeats = repeated_runs(f)
    if repeats:
        lines += ["", "## Distance runs that repeat others (identical measures in every run)", "",
                  "| world | distance conditions | repeating a phi or earlier distance condition | runs "
                  "| runs repeating none |", "| --- | --- | --- | --- | --- |"]
        lines += [f"| {w} | {n} | {r} | {runs} | {fresh} |" for w, n, r, runs, fresh in repeats]
        lines.append(f"| all | {sum(t[1] for t in repeats)} | {sum(t[2] for t in repeats)} | "
                     f"{sum(t[3] for t in repeats)} | {sum(t[4] for t in repeats)} |")
    lines += ["", "## Families (Holm's correction runs over each)", "", "| family | tests |", "| --- | --- |"]
    lines += [f"| {fam.name} | {len(fam.tests)} |" for fam in j.families.values()]
    lines += ["", "## Every test", "",
              "| family | world | kind | a | b | column | n | mean a | mean b | a − b | r | p | Holm p |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for fam in j.families.values():
        for t in fam.tests:
            kind = t["kind"] if t["kind"] == "diff" else f"equiv ±{t['margin']:g}"
            lines.append(f"| {fam.name} | {t['world']} | {kind} | {t['a']} | {t['b']} | {t['column']} | {t['n']} | "
                         f"{t['mean_a']:.4g} | {t['mean_b']:.4g} | {t['diff']:+.4g} | {t['r']:+.2f} | "
                         f"{fmt_p(t['p'])} | {fmt_p(t['p_holm'])} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
