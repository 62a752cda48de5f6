#!/usr/bin/env bash
# Submits a whole rpb experiment programme to Slurm as four dependent jobs: the sweeps as a job
# array of N shards, a merge, the comparisons (configured from the merged sweeps) as a second
# array, and a final merge into OUT/merged. Prints the final job's id.
# Usage: submit.sh RPB OUT N [experiment options...]
#   e.g. submit.sh "$PWD/build/apps/rpb" /scratch/rpb-paper 16 --world all --backend bullet --scale paper
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export RPB=$1 OUT=$2
n=$3
shift 3
export ARGS="$*"
mkdir -p "$OUT"
cd "$OUT"
sweeps=$(PHASE=sweeps sbatch --parsable --export=ALL --array=1-"$n" "$here/experiment.sbatch")
merge1=$(sbatch --parsable --export=ALL --dependency=afterok:"$sweeps" "$here/merge.sbatch")
comparisons=$(PHASE=comparisons sbatch --parsable --export=ALL --dependency=afterok:"$merge1" --array=1-"$n" "$here/experiment.sbatch")
sbatch --parsable --export=ALL --dependency=afterok:"$comparisons" "$here/merge.sbatch"
