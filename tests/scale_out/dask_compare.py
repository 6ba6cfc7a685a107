#!/usr/bin/python3
"""Compare batch's OUT.jsonl with dask_batch.py's: the same ids, case hashes,
error lines and pointers, and the same analyses except the case's source
(which names how each tool was given the case).  Error messages are worded
by each reader and are not compared."""
import json
import sys

batch = [json.loads(l) for l in open(sys.argv[1], encoding="utf-8")]
dask = [json.loads(l) for l in open(sys.argv[2], encoding="utf-8")]
assert len(batch) == len(dask), (len(batch), len(dask))
for b, d in zip(batch, dask):
    assert b["id"] == d["id"] and b["case_hash"] == d["case_hash"], (b["id"], d["id"], b["case_hash"], d["case_hash"])
    assert ("error" in b) == ("error" in d), b["id"]
    if "error" in b:
        assert b["error"]["line"] == d["error"]["line"] and b["error"]["pointer"] == d["error"]["pointer"], (b, d)
        continue
    for r in (b, d):
        del r["analysis"]["case"]["source"]
    assert b["analysis"] == d["analysis"], b["id"]
print(f"{len(batch)} result lines agree")
