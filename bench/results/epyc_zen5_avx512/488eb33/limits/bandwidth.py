#!/usr/bin/env python3
"""Copy bandwidth of this VM by array size (numpy copyto, read + write bytes counted), median of 15."""
import sys, time, statistics
import numpy as np
for mb in (0.5, 4, 16, 64, 1024):
    n = int(mb * 2**20 / 8)
    a = np.ones(n); b = np.empty_like(a)
    reps = max(3, int(2**28 / (n * 8)))
    ts = []
    for _ in range(15):
        t = time.perf_counter()
        for _ in range(reps): np.copyto(b, a)
        ts.append((time.perf_counter() - t) / reps)
    t = statistics.median(ts)
    print(f"{sys.argv[1] if len(sys.argv) > 1 else ''} array {mb:g} MiB: {2 * n * 8 / t / 1e9:.1f} GB/s (read + write)", flush=True)
