#!/usr/bin/env bash
# scripts/physical_stats.py against hand-computed answers (docs/RESULTS.md, "Under drifting
# physics"). Six seed-paired runs: in world w RPB is lower than "a" in all six and higher than "b"
# in all six, in world v lower than "a" in all six, so each exact two-sided Wilcoxon signed-rank p is
# 2 / 2^6 = 0.03125 and r is -1 or +1. Holm's correction runs over the file's three comparisons,
# both worlds together (one family, docs/RESULTS.md): the three equal p become 3 x 0.03125 = 0.09375,
# none significant at 0.05 (per world, w's two would have been 0.0625 and v's one 0.0312,
# significant). Runs whose seeds differ are refused in one line.
# Usage: physical_stats_test.sh SOURCE_DIR
set -euo pipefail
src=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
{
  echo "world,algorithm,run,seed,mean_loss,mean_greedy_loss"
  for k in 0 1 2 3 4 5; do
    echo "w,rpb,$k,$((100 + k)),$k,0"
    echo "w,a,$k,$((100 + k)),$((k + k + 1)),0"  # RPB lower by k + 1: distinct magnitudes
    echo "w,b,$k,$((100 + k)),$((k - k - 1)),0"  # RPB higher by k + 1
    echo "v,rpb,$k,$((200 + k)),0,0"
    echo "v,a,$k,$((200 + k)),$((k + 1)),0"      # RPB lower by k + 1
  done
} >"$dir/runs.csv"
out=$(/usr/bin/python3 "$src/scripts/physical_stats.py" "$dir/runs.csv")
echo "$out"
grep -qF "| w | a | 6.00 ± 3.74 | yes | -3.50 | -1.00 | 0.0312 | 0.0938 |" <<<"$out" || fail "RPB vs a"
grep -qF "| w | b | -1.00 ± 0.00 | no | +3.50 | +1.00 | 0.0312 | 0.0938 |" <<<"$out" || fail "RPB vs b"
grep -qF "| v | a | 3.50 ± 1.87 | yes | -3.50 | -1.00 | 0.0312 | 0.0938 |" <<<"$out" || fail "RPB vs a in v"
[ "$(grep -cF "RPB significantly lower than none; significantly higher than none" <<<"$out")" -eq 2 ] || fail "verdict"
sed 's/^w,a,3,103,/w,a,3,999,/' "$dir/runs.csv" >"$dir/unpaired.csv"
if /usr/bin/python3 "$src/scripts/physical_stats.py" "$dir/unpaired.csv" >/dev/null 2>"$dir/err"; then
  fail "unpaired runs were accepted"
fi
[ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "not paired" "$dir/err" || fail "expected one line naming the pairing: $(cat "$dir/err")"
echo ok
