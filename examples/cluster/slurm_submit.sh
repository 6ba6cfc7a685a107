#!/bin/bash
# Submit a sharded batch and its merge to Slurm (docs/scale-out.md#slurm):
#
#   examples/cluster/slurm_submit.sh CORPUS.jsonl N RESULT.jsonl [SHARD_DIR]
#
# N array tasks (--array=0-(N-1)), then a merge job that starts only when all
# of them have succeeded (--dependency=afterok).
set -euo pipefail
CORPUS=$1 N=$2 RESULT=$3 OUT=${4:-shards}
here=$(cd "$(dirname "$0")" && pwd)
jid=$(sbatch --parsable --array=0-$((N - 1)) --export=ALL,CORPUS="$CORPUS",SHARDS="$N",OUT="$OUT" \
  "$here/slurm_batch.sbatch")
sbatch --parsable --dependency=afterok:"${jid%%;*}" --export=ALL,OUT="$OUT",RESULT="$RESULT" "$here/slurm_merge.sbatch"
