#!/usr/bin/env bash
# The whole experiment programme at quick scale on the three worlds and the Bullet backend, then
# its figures: every summary and figure must be there. Usage: scripts/quick_check.sh RPB
set -euo pipefail
rpb=$1
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$rpb" experiment all --world all --backend bullet --scale quick --jobs 2 --out "$tmp/quick" >/dev/null 2>&1
/usr/bin/python3 "$root/scripts/plot.py" "$tmp/quick" --backend-label quick >/dev/null 2>&1
passed=0 failed=0
for f in results.json runs.csv prefs.csv figures/phi.png figures/robustness.svg figures/distance.png \
         figures/stationary.png figures/nonstationary.svg figures/tables.md; do
  if [ -s "$tmp/quick/$f" ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "missing: $f"; fi
done
rows=$(($(wc -l <"$tmp/quick/runs.csv") - 1))
# 3 worlds x (10 + 5 + 4 sweep conditions x 2 runs + 2 x 5 algorithms x 2 runs) = 174 runs
if [ "$rows" -eq 174 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "runs.csv has $rows runs, expected 174"; fi
grep -q "Welch" "$tmp/quick/figures/tables.md" && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "no Welch table"; }
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
