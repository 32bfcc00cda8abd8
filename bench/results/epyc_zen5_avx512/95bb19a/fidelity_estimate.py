#!/usr/bin/env python3
"""What the fidelity map's 135 runs (the reference, the single knobs but coarse graining, the two
combinations; d = 0, 3.8, 7.6 mm; seeds 1, 2, 3) take today with `--jobs 2`, predicted: each run's
CPU time in the committed map (docs/results/fidelity/fidelity.csv) over its reference's at the same
d and seed, times today's reference time from the Table 3 sweep beside this file (d = 3.8 mm
between its 3 and 4 mm cases), summed and halved for two jobs.

  python3 fidelity_estimate.py ../../../../docs/results/fidelity/fidelity.csv table3_sweep/table3.csv
"""
import csv
import sys
from collections import defaultdict

fidelity, table3 = sys.argv[1], sys.argv[2]
runs = [r for r in csv.DictReader(open(fidelity)) if not r["variant"].startswith("cg")]
reference = {(r["d_mm"], r["seed"]): float(r["cpu_s"]) for r in runs if r["variant"] == "reference"}
sweep = {(r["d_mm"], r["repetition"]): float(r["wall_s"]) for r in csv.DictReader(open(table3))}


def today(d, seed):
    if d in ("0", "7.6"):
        return sweep[(d, seed)]
    return 0.2 * sweep[("3", seed)] + 0.8 * sweep[("4", seed)]  # 3.8 mm


by_variant = defaultdict(float)
for r in runs:
    by_variant[r["variant"]] += float(r["cpu_s"]) / reference[(r["d_mm"], r["seed"])] * today(r["d_mm"], r["seed"])
total = sum(by_variant.values())
print(f"{len(runs)} runs: {total:.0f} s of one-thread stepping, {total / 2 / 60:.0f} min on two jobs")
for variant, seconds in sorted(by_variant.items(), key=lambda x: -x[1]):
    print(f"  {variant:24s} {seconds:7.0f} s  ({sum(1 for r in runs if r['variant'] == variant)} runs)")
