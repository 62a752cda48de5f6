#!/usr/bin/env bash
# The figure scripts of the physical-drift comparison and of the model gap (docs/RESULTS.md, "Under
# drifting physics"; docs/measurements.md, "The model gap") on small hand-made CSVs. The images must be
# PNGs that decode, drawn (not one colour), and of the size their panels make: physical_stats.py
# draws two 550 × 400 pixel panels per world (two worlds: 1100 × 800); modelgap_figures.py one
# 400 × 320 panel per preference, three to a row (four preferences: 3 × 2 panels, 1200 × 640; one
# preference: 400 × 320). Bad input (a missing column, an empty file, a value that is no number)
# is refused in one line with a non-zero exit, and no output folder is created.
# Usage: figures_test.sh SOURCE_DIR
set -euo pipefail
src=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3

# png_is FILE HEIGHT WIDTH: the file decodes with matplotlib's imread to HEIGHT × WIDTH pixels of
# more than one colour.
png_is() {
  "$py" - "$@" <<'EOF' || fail "$1 is not a drawn $2 × $3 PNG"
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
image = plt.imread(sys.argv[1])
print(sys.argv[1], image.shape)
assert image.shape[:2] == (int(sys.argv[2]), int(sys.argv[3])), image.shape
assert image[..., :3].std() > 0.01, "one colour"
EOF
}

# refused SCRIPT ARGS... : exit non-zero, one line on stderr naming the script, nothing on stdout,
# and no folder $dir/out.
refused() {
  rm -rf "$dir/out"
  if "$py" "$@" >"$dir/stdout" 2>"$dir/err"; then fail "$* was accepted"; fi
  [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "^$(basename "$1"): " "$dir/err" ||
    fail "$*: expected one line naming the script: $(cat "$dir/err")"
  [ ! -s "$dir/stdout" ] || fail "$*: wrote to stdout: $(cat "$dir/stdout")"
  [ ! -e "$dir/out" ] || fail "$*: created the output folder"
  echo "refused: $(cat "$dir/err")"
}

# The physical-drift comparison: two worlds, RPB and one other algorithm, six seed-paired runs.
{
  echo "world,algorithm,run,seed,mean_loss,mean_greedy_loss"
  for k in 0 1 2 3 4 5; do
    echo "w,rpb,$k,$((100 + k)),$k,0"
    echo "w,a,$k,$((100 + k)),$((k + k + 1)),0"
    echo "v,rpb,$k,$((200 + k)),$((k - 1)),0"
    echo "v,a,$k,$((200 + k)),$((5 - k)),0"
  done
} >"$dir/runs.csv"
"$py" "$src/scripts/physical_stats.py" "$dir/runs.csv" --figures "$dir/out" >/dev/null
png_is "$dir/out/physical_mean_loss.png" 800 1100
[ "$(ls "$dir/out")" = "physical_mean_loss.png" ] || fail "physical_stats.py wrote more: $(ls "$dir/out")"
cut -d, -f1-4,6 "$dir/runs.csv" >"$dir/no_column.csv"
refused "$src/scripts/physical_stats.py" "$dir/no_column.csv" --figures "$dir/out"
: >"$dir/empty.csv"
refused "$src/scripts/physical_stats.py" "$dir/empty.csv" --figures "$dir/out"
sed 's/^w,a,3,103,7,/w,a,3,103,seven,/' "$dir/runs.csv" >"$dir/word.csv"
refused "$src/scripts/physical_stats.py" "$dir/word.csv" --figures "$dir/out"

# The model gap: world w with four preferences and world v with one, two settings, the plan and
# a learned policy.
{
  echo "world,setting,policy,w,episodes,return,scalarized,standard_error,planned"
  for w in "0.1 0.9" "0.4 0.6" "0.7 0.3" "0.9 0.1"; do
    echo "w,grid,plan,$w,10,1 2,1.5,0,1.5"
    echo "w,grid,rpb,$w,10,1 1,1.0,0.1,1.5"
    echo "w,force,plan,$w,10,0 1,0.5,0.2,1.5"
    echo "w,force,rpb,$w,10,1 0,0.8,0.1,1.5"
  done
  echo "v,grid,plan,0.5 0.5,10,2 2,2,0,2"
  echo "v,force,rpb,0.5 0.5,10,1 1,1,0.3,2"
} >"$dir/modelgap.csv"
"$py" "$src/scripts/modelgap_figures.py" "$dir/modelgap.csv" "$dir/out" >/dev/null
png_is "$dir/out/modelgap_w.png" 640 1200
png_is "$dir/out/modelgap_v.png" 320 400
[ "$(ls "$dir/out" | tr '\n' ' ')" = "modelgap_v.png modelgap_w.png " ] ||
  fail "modelgap_figures.py wrote more: $(ls "$dir/out")"
cut -d, -f1-7,9 "$dir/modelgap.csv" >"$dir/no_column.csv"
refused "$src/scripts/modelgap_figures.py" "$dir/no_column.csv" "$dir/out"
refused "$src/scripts/modelgap_figures.py" "$dir/empty.csv" "$dir/out"
sed 's/^v,force,rpb,0.5 0.5,10,1 1,1,0.3,/v,force,rpb,0.5 0.5,10,1 1,1,,/' "$dir/modelgap.csv" >"$dir/word.csv"
refused "$src/scripts/modelgap_figures.py" "$dir/word.csv" "$dir/out"
echo ok
