#!/usr/bin/env bash
# One shard of an rpb experiment, as one task of a Slurm job array.
# Environment (set by submit.sh): RPB (the rpb binary), OUT (the experiment folder), PHASE
# (sweeps or comparisons), ARGS (experiment options, e.g. "--world all --backend bullet --scale paper").
#SBATCH --job-name=rpb-shard
#SBATCH --cpus-per-task=2
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
k=$SLURM_ARRAY_TASK_ID
n=$SLURM_ARRAY_TASK_COUNT
sweeps=()
[ "$PHASE" = comparisons ] && sweeps=(--sweeps "$OUT/merged")
# shellcheck disable=SC2086
"$RPB" experiment all $ARGS --jobs "${SLURM_CPUS_PER_TASK:-1}" --phase "$PHASE" --shard "$k/$n" "${sweeps[@]}" --out "$OUT/shard-$k"
