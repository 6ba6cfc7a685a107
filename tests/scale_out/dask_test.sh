#!/bin/bash
# examples/cluster/dask_batch.py on a local Dask cluster gives the results of
# `wrenchcert batch` (as JSON values; docs/scale-out.md#dask).
#   dask_test.sh WRENCHCERT SOURCE_DIR WORK_DIR   (PYTHONPATH: the Python module)
set -euo pipefail
W=$1 SRC=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
/usr/bin/python3 "$SRC/examples/cluster/gen_grasps.py" 40 --dimension 2 > corpus.jsonl
printf '{broken\n{"id": "bad", "case": {"dimension": 2}}\n' >> corpus.jsonl
rc=0; "$W" batch corpus.jsonl --out batch.jsonl -q || rc=$?
[ "$rc" -eq 2 ]
rc=0; /usr/bin/python3 "$SRC/examples/cluster/dask_batch.py" corpus.jsonl --shards 3 --local-workers 2 --out dask.jsonl || rc=$?
[ "$rc" -eq 2 ]
/usr/bin/python3 "$SRC/tests/scale_out/dask_compare.py" batch.jsonl dask.jsonl
