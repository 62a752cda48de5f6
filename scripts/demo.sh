#!/usr/bin/env bash
# Installs, builds and runs the demo on its defaults: the worlds, a short random-policy
# simulation of each on the Bullet backend, a short RPB experiment with its summary, the speed of
# both backends, and a video of the learned policy. Everything lands in out/demo/.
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
echo "== RPB on Deep Sea Treasure, Bullet backend: 2 runs x the paper's 9 preferences x 300 episodes"
"$rpb" run --world dst --algo rpb --runs 2 --episodes-per-pref 300 --seed 1 --force --out "$out/rpb-dst"
echo "== The same with SQ-L re-initialised at each change, for comparison"
"$rpb" run --world dst --algo sql --runs 2 --episodes-per-pref 300 --seed 1 --force --out "$out/sql-dst" | head -1
echo "== Speed (steps per second on one core)"
for world in sar dst rg; do
  for backend in grid bullet; do "$rpb" bench --world "$world" --backend "$backend" --seconds 1; done
done
echo "== Video: the policy RPB learned for the preference (0.2, 0.8), two episodes on the Bullet backend"
"$rpb" render --world dst --policy "$out/rpb-dst/policies/run-000.rpbcs" --pref 0.2,0.8 --episodes 2 \
  --out "$out/rpb-dst.mp4" --frames "$out/rpb-dst-frames"
echo "The video is $out/rpb-dst.mp4 (frames as PNG in $out/rpb-dst-frames/)."
