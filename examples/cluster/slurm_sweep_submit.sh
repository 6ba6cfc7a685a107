#!/bin/bash
# Submit a sharded sweep to Slurm (docs/scale-out.md#sweeps):
#
#   examples/cluster/slurm_sweep_submit.sh SPEC N PREFIX [MAP.png] [ZMAP.png]
#
# grid array -> merge-grid -> refine array -> merge, each step after the
# previous one has succeeded (--dependency=afterok).
set -euo pipefail
SPEC=$1 N=$2 PREFIX=$3 MAP=${4:-} ZMAP=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
env="ALL,SPEC=$SPEC,SHARDS=$N,PREFIX=$PREFIX,MAP=$MAP,ZMAP=$ZMAP"
a=$(sbatch --parsable --array=0-$((N - 1)) --export="$env,STEP=grid" "$here/slurm_sweep.sbatch")
b=$(sbatch --parsable --dependency=afterok:"${a%%;*}" --export="$env,STEP=merge-grid" "$here/slurm_sweep.sbatch")
c=$(sbatch --parsable --array=0-$((N - 1)) --dependency=afterok:"${b%%;*}" --export="$env,STEP=refine" "$here/slurm_sweep.sbatch")
sbatch --parsable --dependency=afterok:"${c%%;*}" --export="$env,STEP=merge" "$here/slurm_sweep.sbatch"
