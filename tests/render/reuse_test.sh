#!/usr/bin/env bash
# What the renderer keeps from frame to frame (the still casters' shadow depth, the background;
# docs/rendering.md "Speed") changes no pixel: the PNG frames of whole episodes filmed as usual are
# the bytes of those filmed with --no-reuse (every frame drawn whole), on worlds with moving fires,
# rolling debris and pursuing enemies, relocation between episodes, two views and both sample counts.
# Usage: reuse_test.sh RPB_EXE
set -euo pipefail
rpb=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failed=0
check() {
  rm -rf "$dir/a" "$dir/b"
  "$rpb" render "$@" --width 320 --height 240 --frames "$dir/a" --out "$dir/a.mp4" >/dev/null
  "$rpb" render "$@" --width 320 --height 240 --frames "$dir/b" --out "$dir/b.mp4" --no-reuse >/dev/null
  local n differ
  n=$(find "$dir/a" -name '*.png' | wc -l)
  differ=$(diff -rq "$dir/a" "$dir/b" | wc -l || true)
  if [ "$n" -lt 50 ] || [ "$differ" -ne 0 ]; then
    echo "FAIL: $differ of $n frames differ: $*"
    failed=1
  fi
}
check --world sar --seed 3 --backend bullet --dynamics force --debris on --nonstationary --episodes 2
check --world rg --seed 6 --backend bullet --dynamics force --pursuit on --view top --samples 1
check --world dst --seed 2 --backend grid --episodes 2
[ "$failed" -eq 0 ] && echo "the kept and the whole frames are the same"
