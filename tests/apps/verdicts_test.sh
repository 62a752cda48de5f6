#!/usr/bin/env bash
# scripts/verdicts.py against hand-computed answers (docs/RESULTS.md, "How the claims are judged").
# A hand-made folder, world sar (equivalence margin 2), ten seed-paired runs per condition:
# - nonstationary: RPB's reward is above SQ-L's by k + 1 in run k and its loss below by k + 1;
#   RFPB's reward is below RPB's by 1.0, 1.1, ..., 1.8 and 2.1. Greedy: SQ-L and RFPB equal RPB.
#   Exact Wilcoxon signed-rank p: ten differences of one sign, distinct magnitudes, two-sided
#   2 / 2^10 = 0.001953. TOST of RPB − RFPB within ±2: d + 2 is all positive (one-sided p 1 / 2^10);
#   d − 2 is −1.0 ... −0.2 and +0.1, whose one positive has the smallest rank, W+ = 1, so the
#   one-sided p is P(W+ <= 1) = 2 / 2^10: TOST p 0.001953. Greedy RFPB: d = 0, TOST p 1 / 2^10.
#   Identical samples have p 1. The family holds eight tests (RFPB reward difference and
#   equivalence, SQ-L reward and loss, each online and greedy); Holm: 8 x 1/1024 = 0.0078 for the
#   smallest, 7 x 2/1024 = 0.0137 for the four of 2/1024, 1 for the three of 1.
# - stationary, its own family of eight tests (SQ-L and the control sql-keep, reward and loss,
#   online and greedy): RPB's reward above SQ-L's and sql-keep's by k + 1, the rest equal: Holm
#   8 x 2/1024 = 0.0156 for both (7 x 2/1024 for the second, raised to the first's).
#   The control is reported in the controls table as "better".
# - phi, its own family: the paper's phi for sar is 0.25 (results.json); losses 0 at 0.20, k + 1 at
#   0.25 and 2 (k + 1) at 0.30, so 0.20 is best and every pair differs in one direction: three
#   tests (0.20 vs 0.25 and 0.30, 0.25 vs 0.30), each 2/1024, Holm 3 x 2/1024 = 0.0059. "0.25 is
#   the optimum" does not hold; "higher phi gives a higher loss" holds.
# - robustness: stability, iod and regret give the same sum of medians in every run: not testable.
# - distance: euclidean-phi-0.2 repeats phi-0.20's runs (every measure equal), cosine-phi-0.1 has
#   the sum of medians k, above Euclidean's 0 in nine runs (run 0 ties and is dropped): one test,
#   2 / 2^9 = 0.0039, alone in its family, so Euclidean is significantly below cosine and "Euclidean
#   is the best" does not hold; of the 20 distance runs, 10 repeat none.
# A folder whose conditions do not meet the same seeds, or that lacks runs.csv, is refused in one
# line and --out is not written.
# Usage: verdicts_test.sh SOURCE_DIR
set -euo pipefail
src=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir "$dir/f"
echo '{"plan": {"worlds": ["sar"], "config": "paper", "backend": "grid"}, "cells":
  [{"experiment": "robustness", "world": "sar", "condition": "stability", "rpb": {"phi": 0.25}}]}' \
  >"$dir/f/results.json"
awk 'BEGIN {
  print "experiment,world,condition,run,seed," \
        "mean_loss,mean_gamma_c,mean_greedy_end,mean_greedy_loss,sum_median"
  for (k = 0; k < 10; k++) {
    s = 100 + k
    printf "phi,sar,phi-0.20,%d,%d,0,0,0,0,0\n", k, s
    printf "phi,sar,phi-0.25,%d,%d,%d,0,0,0,0\n", k, s, k + 1
    printf "phi,sar,phi-0.30,%d,%d,%d,0,0,0,0\n", k, s, 2 * (k + 1)
    printf "robustness,sar,stability,%d,%d,0,0,0,0,%d\n", k, s, k
    printf "robustness,sar,iod,%d,%d,0,0,0,0,%d\n", k, s, k
    printf "robustness,sar,regret,%d,%d,0,0,0,0,%d\n", k, s, k
    printf "distance,sar,euclidean-phi-0.2,%d,%d,0,0,0,0,0\n", k, s
    printf "distance,sar,cosine-phi-0.1,%d,%d,0,0,0,0,%d\n", k, s, k
    printf "nonstationary,sar,rpb,%d,%d,0,0,0,0,0\n", k, s
    printf "nonstationary,sar,sql,%d,%d,%d,%d,0,0,0\n", k, s, k + 1, -(k + 1)
    printf "nonstationary,sar,rfpb,%d,%d,0,%.1f,0,0,0\n", k, s, (k < 9 ? -(1 + k / 10) : -2.1)
    printf "stationary,sar,rpb,%d,%d,0,0,0,0,0\n", k, s
    printf "stationary,sar,sql,%d,%d,0,%d,0,0,0\n", k, s, -(k + 1)
    printf "stationary,sar,sql-keep,%d,%d,0,%d,0,0,0\n", k, s, -(k + 1)
  }
}' >"$dir/f/runs.csv"
py=/usr/bin/python3
"$py" "$src/scripts/verdicts.py" "$dir/f" --out "$dir/v.md"
out=$(cat "$dir/v.md")
row() { grep -F "| $1 |" <<<"$out" | head -1; }
has() { grep -qF -- "$2" <<<"$1" || fail "expected '$2' in: $1"; }
r=$(row "Non-stationary: RPB's reward comparable to RFPB's")
has "$r" "| **holds** | **holds** |"
has "$r" "RPB 0 vs rfpb -1.47, diff +1.47, equivalence within ±2: Holm p 0.014; difference Holm p 0.014"
r=$(row "Non-stationary: RPB's reward above SQ-L's")
has "$r" "| **holds** | **does not hold** |"
has "$r" "RPB 0 vs sql -5.5 (r +1.00, Holm p 0.014)"
r=$(row "Non-stationary: RPB's loss below SQ-L's")
has "$r" "| **holds** | **does not hold** |"
has "$r" "RPB 0 vs sql 5.5 (r -1.00, Holm p 0.014)"
has "$(row "Non-stationary: RPB's reward above OLS's")" "| **no data** | **no data** |"
r=$(grep -F "| Non-stationary: RPB's reward comparable to RFPB's | **holds** |" <<<"$out" | tail -1)
has "$r" "equivalence within ±2: Holm p 0.0078; difference Holm p 1"
r=$(row "Stationary: RPB's reward above SQ-L's")
has "$r" "| **holds** | **does not hold** |"
has "$r" "RPB 0 vs sql -5.5 (r +1.00, Holm p 0.016)"
has "$out" "| nonstationary | 8 |"
has "$out" "| stationary | 8 |"
control_row="| stationary | sar | stationary | reward | online | 0 | sql-keep | -5.5 | +5.5 | +1.00 | 0.002 "
has "$out" "$control_row| 0.016 | better |"
has "$out" "| stationary | sar | stationary | loss | online | 0 | sql-keep | 0 | +0 | +0.00 | 1 | 1 | not separated |"
test_row="| nonstationary | sar | equiv ±2 | rpb | rfpb | mean_gamma_c | 10 | 0 | -1.47 | +1.47 | +1.00 "
test_row+="| 0.002 | 0.014 |"
has "$out" "$test_row"
r=$(row "φ: the paper's threshold (0.25 on SAR, 0.15 on DST and RG) has the lowest loss")
has "$r" "| **does not hold** | — | best 0.20 (loss 0); 0.25 5.5, significantly worse (Holm p 0.0059) |"
r=$(row "φ: no one threshold fits every world")  # a claim about worlds together: one world cannot test it
has "$r" "| **not testable** | — | best 0.20; best or tied: 0.20 |"
r=$(row "φ on SAR: thresholds above 0.25 give a significantly higher loss")
has "$r" "| **holds** | — | loss at 0.25: 5.5; significantly higher at 0.30; not higher at none |"
r=$(row "Robustness: regret gives the best reward of the five metrics")
has "$r" "| **not testable** | — | every metric gives the same sum of medians in all 10 runs |"
has "$out" "| phi | 3 |"
r=$(row "Distance: Euclidean is the best of the four")
has "$r" "| **does not hold** | — | Euclidean (at φ 0.2) 0; the same sum of medians in every run as none;"
has "$r" "significantly above none; tied with none; below cosine |"
test_row="| distance | sar | diff | euclidean-phi-0.2 | cosine-phi-0.1 | sum_median | 10 | 0 | 4.5 | -4.5 | -1.00 "
has "$out" "$test_row| 0.0039 | 0.0039 |"
has "$out" "| sar | 2 | 1 | 20 | 10 |"
# Held-out seeds: the sweep chooses 0.20 (lowest loss); on other seeds (200 + k) the paper's 0.25 has
# loss 0 and 0.20 has k + 1, so the chosen phi is worse in all ten pairs: 2/1024, alone in its family,
# and the paper's phi is not worse than the choice. A "held-out" folder with the sweep's own seeds
# is refused.
mkdir "$dir/h"
awk 'BEGIN {
  print "experiment,world,condition,run,seed,mean_loss,mean_gamma_c,mean_greedy_end,mean_greedy_loss,sum_median"
  for (k = 0; k < 10; k++) {
    printf "phi,sar,phi-0.20,%d,%d,%d,0,0,0,0\n", k, 200 + k, k + 1
    printf "phi,sar,phi-0.25,%d,%d,0,0,0,0,0\n", k, 200 + k
  }
}' >"$dir/h/runs.csv"
"$py" "$src/scripts/verdicts.py" "$dir/f" --held-out "$dir/h" --out "$dir/vh.md"
r=$(grep -F "| φ on held-out seeds" "$dir/vh.md")
has "$r" "| **holds** | — | chosen 0.20: held-out loss 5.5 vs the paper's 0.25 0 (10 runs, r +1.00, Holm p 0.002) |"
has "$(cat "$dir/vh.md")" "| phi (held-out) | 1 |"
if "$py" "$src/scripts/verdicts.py" "$dir/f" --held-out "$dir/f" >/dev/null 2>"$dir/err"; then
  fail "a held-out folder with the sweep's own seeds was accepted"
fi
grep -q "shares seeds with" "$dir/err" || fail "the shared seeds' message: $(cat "$dir/err")"
# Refusals: one line, non-zero, nothing written.
sed 's/^stationary,sar,sql,3,103,/stationary,sar,sql,3,999,/' "$dir/f/runs.csv" >"$dir/unpaired.csv"
cp -r "$dir/f" "$dir/g" && mv "$dir/unpaired.csv" "$dir/g/runs.csv"
for bad in "$dir/g" "$dir/nothing"; do
  if "$py" "$src/scripts/verdicts.py" "$bad" --out "$dir/bad.md" >/dev/null 2>"$dir/err"; then
    fail "$bad was accepted"
  fi
  [ "$(wc -l <"$dir/err")" -eq 1 ] || fail "expected one line: $(cat "$dir/err")"
  [ ! -e "$dir/bad.md" ] || fail "--out written for $bad"
done
grep -q "cannot read" "$dir/err" || fail "the missing folder's message: $(cat "$dir/err")"
"$py" "$src/scripts/verdicts.py" "$dir/g" >/dev/null 2>"$dir/err" || true
grep -q "stationary sar: rpb and sql do not meet the same seeds" "$dir/err" || fail "the unpaired folder's message"
echo ok
