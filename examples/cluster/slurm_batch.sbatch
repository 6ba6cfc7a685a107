#!/bin/bash
# One shard of a batch run as a Slurm job-array task (docs/scale-out.md#slurm).
#
#   sbatch --array=0-$((N-1)) --export=ALL,CORPUS=corpus.jsonl,SHARDS=$N,OUT=shards \
#          examples/cluster/slurm_batch.sbatch
#
# Task K analyses the corpus lines with index mod N = K into OUT/batch.K.jsonl.
# --resume: a task that was killed (time limit, preemption) and requeued goes
# on from its journal OUT/batch.K.jsonl.partial and writes the same bytes.
# Exit 2 (some lines are bad input; they are error lines in the shard) counts
# as success, so that the dependent merge job (slurm_merge.sbatch) runs.
#SBATCH --job-name=wrenchcert-batch
#SBATCH --cpus-per-task=32
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --output=wrenchcert-batch-%A_%a.log
set -euo pipefail
: "${CORPUS:?set CORPUS to the JSONL corpus}"
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS}}
OUT=${OUT:-shards}
WRENCHCERT=${WRENCHCERT:-wrenchcert}
K=${SLURM_ARRAY_TASK_ID:?not a job-array task (SLURM_ARRAY_TASK_ID unset)}
mkdir -p "$OUT"
rc=0
"$WRENCHCERT" batch "$CORPUS" --shard "$K/$SHARDS" --out "$OUT/batch.$K.jsonl" --resume -q \
  -j "${SLURM_CPUS_PER_TASK:-0}" || rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || exit "$rc"
