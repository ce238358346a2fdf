#!/usr/bin/env python3
"""CPU time per condition of phugoid.modes_batch on the sweep of bench/peers/python_module.py
(100,000 Ce500 cruise conditions, mass x cg), best of N calls after one warm-up: the profiling
measure of issue 15. Run it with one rayon thread and one OpenBLAS thread so that only the
batch's own work is counted (an idle OpenBLAS or rayon thread that spins is CPU time too):

    RAYON_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 <venv>/bin/python modes_batch_cpu.py [N_CONDITIONS] [CALLS]

The wall and CPU of the all-cores call are what bench/peers/python_module.py reports.
"""
import importlib.util
import pathlib
import sys
import time

import numpy as np

import phugoid

ROOT = pathlib.Path(__file__).resolve().parents[3]
spec = importlib.util.spec_from_file_location("peer", ROOT / "bench" / "peers" / "python_module.py")
peer = importlib.util.module_from_spec(spec)
spec.loader.exec_module(peer)

n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
calls = int(sys.argv[2]) if len(sys.argv) > 2 else 5
base = phugoid.Aircraft.builtin("citation-500").condition("cruise")
grid = peer.sweep_grid(np, base, n)
assert phugoid.modes_batch(grid, base=base)["valid"].all()
best = float("inf")
for _ in range(calls):
    c = time.process_time()
    phugoid.modes_batch(grid, base=base)
    best = min(best, time.process_time() - c)
print(f"CPU per condition {best / n * 1e6:.3f} us (best of {calls}, n={n})")
