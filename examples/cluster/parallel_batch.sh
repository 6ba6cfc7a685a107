#!/bin/bash
# A sharded batch through GNU parallel (docs/scale-out.md#gnu-parallel):
#
#   examples/cluster/parallel_batch.sh CORPUS.jsonl N RESULT.jsonl [SHARD_DIR]
#
# Environment: WRENCHCERT (the binary, default wrenchcert), JOBS (parallel's
# job slots, default one per core), THREADS (-j of each shard, default 1),
# SSHLOGINFILE (run the shards on the machines listed there, e.g. one
# "8/user@node1" per line; ":" is this machine; the shard directory must be
# on a file system the machines share: --workdir . runs them in $PWD).
#
# --joblog records each finished shard; rerunning the same command after an
# interruption (--resume) starts only the shards that did not finish, and
# batch --resume lets a half-done shard go on from its journal.  Exit 2 of a
# shard (bad lines, recorded as error lines) counts as done.
set -euo pipefail
CORPUS=$1 N=$2 RESULT=$3 OUT=${4:-shards}
WRENCHCERT=${WRENCHCERT:-wrenchcert}
mkdir -p "$OUT"
remote=()
[ -z "${SSHLOGINFILE:-}" ] || remote=(--sshloginfile "$SSHLOGINFILE" --workdir .)
parallel --joblog "$OUT/joblog" --resume --halt now,fail=1 -j "${JOBS:-100%}" "${remote[@]}" \
  "'$WRENCHCERT' batch '$CORPUS' --shard {}/$N --out '$OUT/batch.{}.jsonl' --resume -q -j ${THREADS:-1} || test \$? -eq 2" \
  ::: $(seq 0 $((N - 1)))
exec "$WRENCHCERT" merge "$OUT"/batch.*.jsonl --out "$RESULT"
