#!/usr/bin/python3
"""Analyse a JSONL corpus on a Dask cluster with the wrenchcert Python module.

    PYTHONPATH=<build>/python /usr/bin/python3 examples/cluster/dask_batch.py \
        CORPUS.jsonl --shards N --out RESULTS.jsonl [--scheduler tcp://host:8786 | --local-workers W]

Task K of N analyses the corpus lines whose index (0-based, blank lines not
counted) has index mod N = K -- the same subset as `wrenchcert batch --shard
K/N` -- and the client writes one result line per case in input order:
{"id", "case_hash", "analysis" | "error": {"line", "message", "pointer"}},
ids and case hashes as batch computes them (docs/scale-out.md#dask).  The
analysis objects are those of `wrenchcert analyze --json`, re-serialized by
Python, so RESULTS.jsonl equals batch's output as JSON values, not byte for
byte (for the bytes, run `wrenchcert batch` shards, e.g. through Slurm).
Every worker reads the corpus itself: put it on a file system they share.
"""
import argparse
import json
import os
import sys


def fnv1a64_hex(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) % 2**64
    return f"{h:016x}"


def exact_int(text):
    # wrenchcert reads integer literals that fit 64 bits as integers, every
    # other number as the string of its source text (parse_json_exact).
    v = int(text)
    return v if -(2**63) <= v < 2**64 else text


def exact_loads(text):
    return json.loads(text, parse_float=str, parse_int=exact_int)


def canonical(value):
    # nlohmann::json::dump(): sorted keys, no whitespace, UTF-8 unescaped.
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def analyse_line(text, line, name, base_dir):
    import wrenchcert  # imported on the worker

    where = f"{name}:{line}"
    result = {"id": line, "case_hash": None}

    def error(message, pointer):
        result["error"] = {"line": line, "message": message, "pointer": pointer}
        return result

    text = text[:-1] if text.endswith("\r") else text
    try:
        doc = exact_loads(text)
    except ValueError as e:
        result["case_hash"] = fnv1a64_hex(text.encode())
        return error(f"{where}: malformed JSON ({e})", "")
    case, prefix = doc, ""
    if isinstance(doc, dict) and ("id" in doc or "case" in doc or "path" in doc):
        if "id" in doc:
            if not isinstance(doc["id"], (str, int)) or isinstance(doc["id"], bool):
                return error(f"{where}: at /id: a string or an integer", "/id")
            result["id"] = doc["id"]
        if ("case" in doc) == ("path" in doc):
            return error(f"{where}: a line with an id needs \"case\" or \"path\" (one of them)", "/case")
        if "case" in doc:
            case, prefix = doc["case"], "/case"
        else:
            path = doc["path"]
            if not isinstance(path, str) or not path:
                return error(f"{where}: at /path: a case file path", "/path")
            path = path if os.path.isabs(path) else os.path.normpath(os.path.join(base_dir, path))
            try:
                with open(path, "rb") as f:
                    raw = f.read()
            except OSError as e:
                return error(f"{path}: {e.strerror}", "/path")
            try:
                case = exact_loads(raw.decode("utf-8"))
            except ValueError as e:
                result["case_hash"] = fnv1a64_hex(raw)
                return error(f"{path}: malformed JSON ({e})", "")
    result["case_hash"] = fnv1a64_hex(canonical(case).encode())
    try:
        analysis = wrenchcert.analyze(wrenchcert.load_case(case))
        result["analysis"] = json.loads(analysis.to_json())
    except wrenchcert.InputError as e:
        pointer = e.pointer if not prefix or not e.pointer else prefix + ("" if e.pointer == "/" else e.pointer)
        return error(e.message, pointer)
    return result


def run_shard(corpus, k, n, name):
    """Shard k of n: [(index, result line)] for the lines index mod n = k."""
    base_dir = os.path.dirname(corpus) or "."
    out, index = [], 0
    with open(corpus, encoding="utf-8", newline="\n") as f:
        for number, text in enumerate(f, start=1):
            text = text[:-1] if text.endswith("\n") else text
            if not text.strip(" \t\r"):
                continue
            if index % n == k:
                out.append((index, json.dumps(analyse_line(text, number, name, base_dir),
                                              separators=(",", ":"), ensure_ascii=False)))
            index += 1
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("corpus")
    ap.add_argument("--shards", type=int, required=True, help="N: the number of Dask tasks")
    ap.add_argument("--out", required=True)
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running dask scheduler (tcp://host:8786)")
    where.add_argument("--local-workers", type=int, default=2, help="else: a local cluster of this many processes")
    a = ap.parse_args()
    from dask.distributed import Client, LocalCluster

    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.local_workers, threads_per_worker=1, processes=True,
                                     dashboard_address=None))
    with client:
        futures = client.map(run_shard, [a.corpus] * a.shards, range(a.shards), [a.shards] * a.shards,
                             [a.corpus] * a.shards, pure=False)
        shards = client.gather(futures)
    lines = sorted((item for shard in shards for item in shard), key=lambda item: item[0])
    bad = sum('"error":' in text and json.loads(text).get("error") is not None for _, text in lines)
    tmp = a.out + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        for _, text in lines:
            f.write(text + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, a.out)  # never a partial output file
    print(f"dask_batch: {len(lines)} case(s) from {a.shards} task(s), {bad} bad input; wrote {a.out}")
    return 2 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
