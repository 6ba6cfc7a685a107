#!/bin/bash
# Scaling figures for docs/scale-out.md#scaling-figures (a benchmark, not a test):
# cases per second of `wrenchcert batch` on a generated corpus of spatial two-
# and three-finger grasps, for 1 process and for 2 processes (2 shards run at
# once, then merged), and the cost of the merge.
#
#   bench/scale_out.sh [BUILD_DIR] [CASES]        (defaults: build, 2000)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$here/build}
CASES=${2:-2000}
W=$BUILD/wrenchcert
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
/usr/bin/python3 "$here/examples/cluster/gen_grasps.py" "$CASES" --dimension 3 --contacts 2,3 > corpus.jsonl
now() { date +%s.%N; }
rate() { /usr/bin/python3 -c "print(f'{$CASES / ($2 - $1):.1f}')"; }

t0=$(now)
"$W" batch corpus.jsonl --out one.jsonl -j 1 -q > /dev/null
t1=$(now)
"$W" batch corpus.jsonl --shard 0/2 --out s0.jsonl -j 1 -q > /dev/null &
"$W" batch corpus.jsonl --shard 1/2 --out s1.jsonl -j 1 -q > /dev/null &
wait
t2=$(now)
"$W" merge s0.jsonl s1.jsonl --out two.jsonl > /dev/null
t3=$(now)
"$W" batch corpus.jsonl --out threads.jsonl -j 2 -q > /dev/null
t4=$(now)
cmp one.jsonl two.jsonl
cmp one.jsonl threads.jsonl
bytes=$(wc -c < one.jsonl)
echo "corpus: $CASES spatial grasps (2 and 3 fingers, 4-edge pyramids), $(nproc) cores"
echo "1 process  (-j 1):           $(rate "$t0" "$t1") cases/s  ($(/usr/bin/python3 -c "print(f'{($t1 - $t0) * 1000 / $CASES:.2f}')") ms per case)"
echo "2 processes (2 shards):      $(rate "$t1" "$t2") cases/s"
echo "1 process, 2 threads (-j 2): $(rate "$t3" "$t4") cases/s"
echo "merge of 2 shards:           $(/usr/bin/python3 -c "print(f'{($t3 - $t2):.3f} s, {($t3 - $t2) * 1e6 / $CASES:.1f} us per line')")"
echo "output:                      $bytes bytes, $((bytes / CASES)) bytes per case"
