#!/bin/bash
# Scores a season on a Slurm cluster: one array task per shard, then `optiline batch merge`.
#
#   sbatch --array=1-16 examples/cluster/score-season.sbatch SEASON OUT [batch xc options...]
#   # when the array is done (or: sbatch --dependency=afterok:JOBID --wrap "..."):
#   optiline batch merge OUT/shard-*-of-16 -o OUT/season
#
# SEASON: what `optiline batch xc` takes (folders, IGC files, manifest CSVs) on a file system
# every node sees; give every task the same SEASON arguments, so each picks its shard of the
# same list. Shard I of N (N = the array's task count) goes to OUT/shard-I-of-N; a task that is
# rerun (requeue, preemption) skips the flights it already scored. Environment: OPTILINE (the
# executable, default `optiline` on PATH). Tested on a single-node Slurm by
# tests/cluster/slurm_recipe_test.sh.
#SBATCH --job-name=score-season
#SBATCH --cpus-per-task=2
#SBATCH --output=score-season-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N score-season.sbatch SEASON OUT [optiline batch xc options]" >&2
  exit 2
fi
season="$1"
out="$2"
shift 2
n="${SLURM_ARRAY_TASK_COUNT}"
i=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))  # 1..N whatever the array's numbering
rc=0
"${OPTILINE:-optiline}" batch xc "$season" -o "$out/shard-$i-of-$n" --shard "$i/$n" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@" || rc=$?
# Exit 1 means some flights failed: they are rows with their errors, the shard is complete.
[ "$rc" -le 1 ] || exit "$rc"
