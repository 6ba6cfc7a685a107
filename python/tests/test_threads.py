"""The GIL is released while wrenchcert computes.

* the same answers from four threads analysing one Case at once;
* progress: while another thread analyses (a 64 x 8 bowl, about 0.1 s),
  this thread keeps running Python code; with the GIL held it would stall
  for a whole analysis.  The longest stall must stay below half an analysis
  (loose: a loaded machine still time-slices the threads every few ms).
* the speed-up of two threads over one is a timing, so it is reported by
  bench/python_overhead.py (docs/python.md#performance), not asserted here.
"""

import threading
import time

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

