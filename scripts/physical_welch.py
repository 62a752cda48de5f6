#!/usr/bin/env python3
# Welch's t-test of RPB's per-run mean loss against each algorithm's, per world (runs.csv of
# rpb experiment physical); the two-sided p from Student's t with Welch's degrees of freedom,
# integrated numerically (no SciPy on this machine). Usage: physical_welch.py RUNS_CSV
import csv, math, sys
from collections import defaultdict
rows = defaultdict(list)
for r in csv.DictReader(open(sys.argv[1])):
    rows[(r["world"], r["algorithm"])].append(float(r["mean_loss"]))
def t_sf(t, df):  # P(T > t), Simpson on the density from t to t + 60 sd
    pdf = lambda x: math.exp(math.lgamma((df + 1) / 2) - math.lgamma(df / 2)) / math.sqrt(df * math.pi) * (1 + x * x / df) ** (-(df + 1) / 2)
    a, b, n = t, t + 200, 20000
    h = (b - a) / n
    return h / 3 * (pdf(a) + pdf(b) + sum((4 if i % 2 else 2) * pdf(a + i * h) for i in range(1, n)))
def stat(v):
    m = sum(v) / len(v)
    return m, math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
worlds = list(dict.fromkeys(w for w, _ in rows))  # in the file's order
print("| world | algorithm | mean loss ± sd | RPB lower? | Welch p (RPB vs it) |")
print("| --- | --- | --- | --- | --- |")
for w in worlds:
    m0, s0 = stat(rows[(w, "rpb")]); n0 = len(rows[(w, "rpb")])
    for a in dict.fromkeys(a for ww, a in rows if ww == w):
        v = rows[(w, a)]; m, s = stat(v); n = len(v)
        if a == "rpb":
            print(f"| {w} | rpb | {m:.2f} ± {s:.2f} | | |"); continue
        se = math.sqrt(s0 ** 2 / n0 + s ** 2 / n)
        if se == 0: p = 1.0 if m == m0 else 0.0
        else:
            t = (m0 - m) / se
            df = se ** 4 / ((s0 ** 2 / n0) ** 2 / (n0 - 1) + (s ** 2 / n) ** 2 / (n - 1))
            p = min(1.0, 2 * t_sf(abs(t), df))
        print(f"| {w} | {a} | {m:.2f} ± {s:.2f} | {'yes' if m0 < m else 'no'} | {p:.3f} |")
