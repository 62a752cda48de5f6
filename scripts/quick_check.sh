#!/usr/bin/env bash
# The whole experiment programme at quick scale on the three worlds and the Bullet backend, then
# its figures: every summary and figure must be there. Usage: scripts/quick_check.sh RPB
set -euo pipefail
rpb=$1
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$rpb" experiment all --world all --backend bullet --scale quick --jobs 2 --out "$tmp/quick" >/dev/null 2>&1
/usr/bin/python3 "$root/scripts/plot.py" "$tmp/quick" --label quick >/dev/null 2>&1
passed=0 failed=0
for f in results.json runs.csv prefs.csv figures/phi.png figures/robustness.svg figures/distance.png \
         figures/distance_best.png figures/baselines.png figures/tables.md figures/stats.csv; do
  if [ -s "$tmp/quick/$f" ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "missing: $f"; fi
done
rows=$(($(wc -l <"$tmp/quick/runs.csv") - 1))
# 3 worlds x 2 runs x (10 phi + 5 metrics + 4 distances x 10 phi + 2 x 7 comparison conditions + 2 baselines)
# = 426 runs: the comparisons' five algorithms and their two controls (sql-keep, rpb-never); conditions
# that repeat another's runs exactly are listed with their twin's runs, and the sweeps' conditions
# under which RPB never hands over another policy (phi 0.50, Euclidean 0.5, Manhattan 0.7071 and
# cosine's two largest thresholds) run as labelled data points.
if [ "$rows" -eq 426 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "runs.csv has $rows runs, expected 426"; fi
for e in stationary nonstationary; do
  for m in reward loss greedy_reward greedy_loss; do
    [ -s "$tmp/quick/figures/${e}_$m.png" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "missing: ${e}_$m.png"; }
  done
done
# Every per-preference comparison of RPB is a paired test with a Holm-adjusted p-value in [0, 1].
python3 - "$tmp/quick/figures/stats.csv" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "bad stats.csv"; }
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["scoring"] == "per preference"]
# worlds x settings x metrics x rivals (rfpb, ols, tlo, sql, sql-keep, rpb-never) x prefs, minus P1 of the loss metrics
assert len(rows) == 3 * 2 * 4 * 6 * 9 - 3 * 2 * 2 * 6 * 1, len(rows)
assert all(0 <= float(r["p_holm"]) <= 1 and float(r["p_holm"]) >= float(r["p"]) for r in rows if r["p"] != "nan")
PY
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
