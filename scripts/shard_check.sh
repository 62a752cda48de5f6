#!/usr/bin/env bash
# Runs an experiment unsharded and in N shards (sweeps, merge, comparisons, merge) and checks that
# the merged folder equals the unsharded one file for file (timing.json aside).
# Usage: scripts/shard_check.sh RPB N [experiment args...]   e.g. shard_check.sh build/apps/rpb 3 --world dst --backend grid --scale quick
set -euo pipefail
rpb=$1 n=$2
shift 2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$rpb" experiment all "$@" --jobs 2 --out "$tmp/whole" >/dev/null 2>&1
for k in $(seq "$n"); do "$rpb" experiment all "$@" --jobs 1 --phase sweeps --shard "$k/$n" --out "$tmp/shard-$k" >/dev/null 2>&1; done
"$rpb" merge --out "$tmp/merged" "$tmp"/shard-* >/dev/null
for k in $(seq "$n"); do "$rpb" experiment all "$@" --jobs 1 --phase comparisons --shard "$k/$n" --sweeps "$tmp/merged" --out "$tmp/shard-$k" >/dev/null 2>&1; done
"$rpb" merge --out "$tmp/merged" "$tmp"/shard-* >/dev/null
if diff -r -x timing.json "$tmp/whole" "$tmp/merged" >/dev/null; then
  echo "sharded ($n shards) and merged output equals the unsharded output: 1 passed, 0 failed"
else
  diff -r -x timing.json "$tmp/whole" "$tmp/merged" | head -5
  echo "sharded and merged output differs: 0 passed, 1 failed"
  exit 1
fi
