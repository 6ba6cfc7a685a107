#!/bin/bash
# The merge job after the batch array (docs/scale-out.md#slurm):
#
#   sbatch --dependency=afterok:$ARRAY_JOB_ID --export=ALL,OUT=shards,RESULT=results.jsonl \
#          examples/cluster/slurm_merge.sbatch
#
# merge checks that the shard files are the N shards of one run (a missing or
# duplicated shard is named, exit 2) and writes the bytes one unsharded
# `wrenchcert batch CORPUS --out RESULT` writes.  Exit 2 also when some result
# lines are errors (bad input), as batch itself does.
#SBATCH --job-name=wrenchcert-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=wrenchcert-merge-%j.log
set -euo pipefail
OUT=${OUT:-shards}
: "${RESULT:?set RESULT to the merged output}"
WRENCHCERT=${WRENCHCERT:-wrenchcert}
exec "$WRENCHCERT" merge "$OUT"/batch.*.jsonl --out "$RESULT"
