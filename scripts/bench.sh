#!/usr/bin/env bash
# Medians of repeated `rpb bench` runs: raw environment steps and SQ-L learning steps per second
# on one core, each world and backend. Usage: scripts/bench.sh [REPEATS] [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rpb="$root/build/apps/rpb"
repeats=${1:-5}
seconds=${2:-1}
printf '%-11s %-7s %-20s %15s\n' world backend measure median_steps_per_s
# Every registered world (rpb worlds lists them, one row each after its header).
for world in $("$rpb" worlds | awk 'NR > 1 { print $1 }'); do
  for backend in grid bullet; do
    for learn in "" --learn; do
      rates=()
      for _ in $(seq "$repeats"); do
        rates+=("$("$rpb" bench --world "$world" --backend "$backend" --seconds "$seconds" $learn |
                   python3 -c 'import json,sys; print(json.load(sys.stdin)["steps_per_second"])')")
      done
      median=$(printf '%s\n' "${rates[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')
      measure=environment
      [ -n "$learn" ] && measure=sql-learning
      printf '%-11s %-7s %-20s %15.0f\n' "$world" "$backend" "$measure" "$median"
    done
  done
done
