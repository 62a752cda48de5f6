#!/usr/bin/env bash
# Merges the shard folders of an rpb experiment into OUT/merged (after each phase).
#SBATCH --job-name=rpb-merge
#SBATCH --output=%x-%j.out
set -euo pipefail
"$RPB" merge --out "$OUT/merged" "$OUT"/shard-*
