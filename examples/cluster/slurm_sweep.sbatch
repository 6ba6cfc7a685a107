#!/bin/bash
# A sharded sweep on Slurm, one script for its four steps (docs/scale-out.md#sweeps):
#
#   STEP=grid        array task K: the grid points index mod N = K  -> OUT/grid.K.jsonl
#   STEP=merge-grid  the grid map                                   -> OUT/grid.jsonl
#   STEP=refine      array task K: the boundary cells j mod N = K   -> OUT/refine.K.jsonl
#   STEP=merge       PREFIX.json, PREFIX.csv (and MAP, ZMAP if set), the bytes of one
#                    `wrenchcert sweep SPEC --out PREFIX [--map MAP] [--zmap ZMAP]`
#
# slurm_sweep_submit.sh chains them with --dependency=afterok.
#SBATCH --job-name=wrenchcert-sweep
#SBATCH --cpus-per-task=32
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --output=wrenchcert-sweep-%A_%a.log
set -euo pipefail
: "${SPEC:?set SPEC to the sweep spec}" "${STEP:?set STEP to grid, merge-grid, refine or merge}"
OUT=${OUT:-sweep-shards}
WRENCHCERT=${WRENCHCERT:-wrenchcert}
JOBS=${SLURM_CPUS_PER_TASK:-0}
mkdir -p "$OUT"
case "$STEP" in
  grid | refine)
    SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS}}
    K=${SLURM_ARRAY_TASK_ID:?not a job-array task (SLURM_ARRAY_TASK_ID unset)}
    if [ "$STEP" = grid ]; then
      exec "$WRENCHCERT" sweep "$SPEC" --shard "$K/$SHARDS" --out "$OUT/grid.$K.jsonl" -q -j "$JOBS"
    fi
    exec "$WRENCHCERT" sweep "$SPEC" --refine "$OUT/grid.jsonl" --shard "$K/$SHARDS" --out "$OUT/refine.$K.jsonl" -q -j "$JOBS"
    ;;
  merge-grid)
    exec "$WRENCHCERT" merge "$OUT"/grid.[0-9]*.jsonl --out "$OUT/grid.jsonl"
    ;;
  merge)
    : "${PREFIX:?set PREFIX for PREFIX.json and PREFIX.csv}"
    pictures=()
    [ -z "${MAP:-}" ] || pictures+=(--map "$MAP")
    [ -z "${ZMAP:-}" ] || pictures+=(--zmap "$ZMAP")
    exec "$WRENCHCERT" merge "$OUT/grid.jsonl" "$OUT"/refine.*.jsonl --out "$PREFIX" "${pictures[@]}"
    ;;
  *) echo "slurm_sweep.sbatch: unknown STEP $STEP" >&2; exit 64 ;;
esac
