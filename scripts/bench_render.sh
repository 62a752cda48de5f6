#!/usr/bin/env bash
# Medians of repeated `rpb render` runs, end to end (simulation, rendering, HUD, encoding):
# frames per second for one SAR episode (seed 3, random policy, Bullet) at each size and picture
# setting, then 1920x1080 and the top and follow views with the default picture.
# Usage: scripts/bench_render.sh [REPEATS] (docs/rendering.md, "Speed").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rpb="$root/build/apps/rpb"
repeats=${1:-3}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '%-10s %-28s %s\n' size picture "median_fps (runs)"
row() {  # SIZE PICTURE-OPTIONS
  local size=$1 picture=$2 rates=() median
  for _ in $(seq "$repeats"); do
    # shellcheck disable=SC2086
    rates+=("$("$rpb" render --world sar --seed 3 --episodes 1 --width "${size%x*}" --height "${size#*x}" $picture \
               --out "$dir/v.mp4" | sed -n 's/.*: \([0-9.]*\) frames\/s.*/\1/p')")
  done
  median=$(printf '%s\n' "${rates[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')
  printf '%-10s %-28s %s (%s)\n' "$size" "${picture:-4x MSAA + shadows}" "$median" "${rates[*]}"
}
for size in 640x480 1280x720; do
  for picture in "" "--no-shadows" "--samples 1" "--samples 1 --no-shadows"; do row "$size" "$picture"; done
done
row 1920x1080 ""
row 640x480 "--view top"
row 640x480 "--view follow"
