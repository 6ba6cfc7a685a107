#!/bin/bash
# A sharded sweep through GNU parallel (docs/scale-out.md#sweeps):
#
#   examples/cluster/parallel_sweep.sh SPEC N PREFIX [SHARD_DIR] [-- MERGE_OPTIONS...]
#
# The grid pass as N shards, the grid map, the refine pass over its boundary
# cells as N shards, then PREFIX.json and PREFIX.csv (and any --map / --zmap
# given after --): the bytes of one `wrenchcert sweep SPEC --out PREFIX ...`.
# Environment as in parallel_batch.sh (WRENCHCERT, JOBS, THREADS, SSHLOGINFILE).
set -euo pipefail
SPEC=$1 N=$2 PREFIX=$3
shift 3
OUT=sweep-shards
if [ $# -gt 0 ] && [ "$1" != "--" ]; then OUT=$1; shift; fi
[ $# -eq 0 ] || shift  # the --
WRENCHCERT=${WRENCHCERT:-wrenchcert}
mkdir -p "$OUT"
remote=()
[ -z "${SSHLOGINFILE:-}" ] || remote=(--sshloginfile "$SSHLOGINFILE" --workdir .)
run() { parallel --joblog "$OUT/joblog.$1" --resume --halt now,fail=1 -j "${JOBS:-100%}" "${remote[@]}" "$2" ::: $(seq 0 $((N - 1))); }
run grid "'$WRENCHCERT' sweep '$SPEC' --shard {}/$N --out '$OUT/grid.{}.jsonl' -q -j ${THREADS:-1}"
"$WRENCHCERT" merge "$OUT"/grid.[0-9]*.jsonl --out "$OUT/grid.jsonl"
run refine "'$WRENCHCERT' sweep '$SPEC' --refine '$OUT/grid.jsonl' --shard {}/$N --out '$OUT/refine.{}.jsonl' -q -j ${THREADS:-1}"
exec "$WRENCHCERT" merge "$OUT/grid.jsonl" "$OUT"/refine.*.jsonl --out "$PREFIX" "$@"
