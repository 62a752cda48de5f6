#!/usr/bin/env bash
# Installs, builds and runs the demo on its defaults: the worlds, a short random-policy
# simulation of each on the Bullet backend, and the speed of both backends.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
rpb="$root/build/apps/rpb"
out="$root/out/demo"
mkdir -p "$out"
echo "== The worlds"
"$rpb" worlds
for world in sar dst rg; do
  "$rpb" simulate --world "$world" --episodes 20 --seed 1 --nonstationary --relocate-every 5 --out "$out/simulate-$world.csv"
  echo "== $world: 20 random-policy episodes on the Bullet backend -> $out/simulate-$world.csv"
  head -4 "$out/simulate-$world.csv"
done
echo "== Speed (steps per second on one core)"
for world in sar dst rg; do
  for backend in grid bullet; do "$rpb" bench --world "$world" --backend "$backend" --seconds 1; done
done
