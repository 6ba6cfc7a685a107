"""The GIL is released while wrenchcert computes.

* progress: while another thread analyses (a 64 x 8 bowl, about 0.1 s),
  this thread keeps running Python code; with the GIL held it would stall
  for a whole analysis.  The longest stall must stay below half an analysis
  (loose: a loaded machine still time-slices the threads every few ms).
* speed-up: two threads analysing a 12 x 8 bowl (96 pyramid edges) take clearly less than twice one thread.
  Reported always; asserted (< 1.9x) only when at least two cores are free,
  since on a shared machine the second thread may simply have no core.
  bench/python_overhead.py reports the same measurement.
"""

import os
import threading
import time

import pytest

import wrenchcert
from conftest import bowl_case

CASE = bowl_case(12, 8)
BIG = bowl_case(64, 8)
ROUNDS = 8


def analyse_rounds(results, i, case=CASE, rounds=ROUNDS):
    for _ in range(rounds):
        results[i] = wrenchcert.analyze(case).z


def test_results_are_the_same_in_threads():
    expected = wrenchcert.analyze(CASE).z
    results = [None] * 4
    threads = [threading.Thread(target=analyse_rounds, args=(results, i)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(r == expected for r in results)


def test_python_runs_while_another_thread_analyses():
    t0 = time.perf_counter()
    wrenchcert.analyze(BIG)
    one = time.perf_counter() - t0
    results = [None]
    worker = threading.Thread(target=analyse_rounds, args=(results, 0, BIG, 3))
    worker.start()
    last, stall, iterations = time.perf_counter(), 0.0, 0
    while worker.is_alive():
        now = time.perf_counter()
        stall = max(stall, now - last)
        last = now
        iterations += 1
    worker.join()
    print(f"one analysis {one * 1e3:.1f} ms; longest stall of the main thread {stall * 1e3:.2f} ms; "
          f"{iterations} iterations meanwhile")
    assert stall < 0.5 * one


def free_cores():
    cpus = len(os.sched_getaffinity(0))
    return cpus - os.getloadavg()[0]


def test_two_threads_are_faster_than_twice_one():
    def timed(n_threads):
        results = [None] * n_threads
        threads = [threading.Thread(target=analyse_rounds, args=(results, i)) for i in range(n_threads)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        return time.perf_counter() - t0

    timed(1)  # warm up
    one = min(timed(1) for _ in range(2))
    two = min(timed(2) for _ in range(2))
    ratio = two / one
    free = free_cores()
    print(f"{ROUNDS} analyses of {CASE.name}: one thread {one:.3f} s, two threads (2 x {ROUNDS}) {two:.3f} s, "
          f"ratio {ratio:.2f} (2.0 = no parallelism); about {free:.1f} cores free")
    if free < 1.8:
        pytest.skip(f"ratio {ratio:.2f} not asserted: only about {free:.1f} cores free")
    assert ratio < 1.9
