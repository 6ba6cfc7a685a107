#!/usr/bin/python3
"""Python call overhead of the wrenchcert module against the C++ API.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--build build] [--rounds 5]

(or .ci/python bench/python_overhead.py).  Needs the build's
bench/wrenchcert_python_overhead (the C++ side, bench/python_overhead.cpp).
For the 4-contact planar cradle (planar_4) and the 12 x 8 spatial bowl
(spatial_12x8) of bench/families.cpp it times, in alternating rounds of C++
and Python so that both see the same machine load:

  analyze    C++: analyze(model) on the parsed case.
             Python: wrenchcert.analyze(case) on a loaded Case, then z and z1
             read as ExactReal values.
  roundtrip  C++: load_case(file) + analyze + to_json(...).dump(2).
             Python: wrenchcert.analyze(path).to_json().

and prints the median and the best of the rounds' medians, the overhead
(Python - C++) / C++ of each, and the time of two Python threads analysing spatial_12x8 against one
(2.0: no parallelism; the GIL is released during analyses).  The numbers in
docs/python.md#performance come from this script.
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import wrenchcert

FAMILIES = {"planar_4": 300, "spatial_12x8": 15}  # family: repetitions per round


def median_seconds(reps, run):
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def python_round(paths):
    out = {}
    for family, reps in FAMILIES.items():
        path = paths[family]
        case = wrenchcert.load_case(path)

        def analyze():
            a = wrenchcert.analyze(case)
            return a.z, a.z1

        out[family] = {"analyze": median_seconds(reps, analyze),
                       "roundtrip": median_seconds(reps, lambda: wrenchcert.analyze(path).to_json())}
    return out


def cpp_round(exe, work):
    out = {}
    for family, reps in FAMILIES.items():
        line = subprocess.run([str(exe), str(work), str(reps), family], check=True, capture_output=True, text=True)
        row = json.loads(line.stdout)
        out[family] = {"analyze": row["analyze"], "roundtrip": row["roundtrip"]}
    return out


def thread_ratio(path, rounds=6):
    case = wrenchcert.load_case(path)

    def work():
        for _ in range(rounds):
            wrenchcert.analyze(case)

    def timed(n):
        threads = [threading.Thread(target=work) for _ in range(n)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        return time.perf_counter() - t0

    timed(1)
    one = min(timed(1) for _ in range(3))
    two = min(timed(2) for _ in range(3))
    return one, two


def fmt(seconds):
    return f"{seconds * 1e6:.0f} µs" if seconds < 1e-3 else f"{seconds * 1e3:.2f} ms"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    root = pathlib.Path(__file__).resolve().parents[1]
    parser.add_argument("--build", default=os.environ.get("WRENCHCERT_BUILD_DIR", root / "build"), type=pathlib.Path)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    exe = args.build / "bench" / "wrenchcert_python_overhead"
    if not exe.exists():
        sys.exit(f"{exe} not found: build the target wrenchcert_python_overhead (WRENCHCERT_BUILD_BENCH=ON)")
    with tempfile.TemporaryDirectory() as work:
        paths = {f: os.path.join(work, f + ".json") for f in FAMILIES}
        cpp, py = [], []
        for _ in range(args.rounds):
            cpp.append(cpp_round(exe, work))  # also writes the case files
            py.append(python_round(paths))
        one, two = thread_ratio(paths["spatial_12x8"])
    cpus = len(os.sched_getaffinity(0))
    print(f"wrenchcert {wrenchcert.__version__}, Python {sys.version.split()[0]}, {cpus} CPUs, "
          f"load average {os.getloadavg()[0]:.1f}; {args.rounds} rounds, each the median of "
          + ", ".join(f"{r} runs of {f}" for f, r in FAMILIES.items()) + "\n")
    # Median and best round: the best is the least disturbed by other jobs.
    print("| case | call | C++ median | Python median | overhead | C++ best | Python best | overhead |")
    print("|---|---|---|---|---|---|---|---|")
    for family in FAMILIES:
        for call in ("analyze", "roundtrip"):
            cells = []
            for pick in (statistics.median, min):
                c = pick(r[family][call] for r in cpp)
                p = pick(r[family][call] for r in py)
                cells.append(f"{fmt(c)} | {fmt(p)} | {100 * (p - c) / c:+.1f} %")
            print(f"| {family} | {call} | " + " | ".join(cells) + " |")
    print(f"\nspatial_12x8, 6 analyses per thread: one thread {one:.3f} s, two threads {two:.3f} s, "
          f"ratio {two / one:.2f} (2.0 = no parallelism)")


if __name__ == "__main__":
    main()
