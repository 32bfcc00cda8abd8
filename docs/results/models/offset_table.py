#!/usr/bin/env python3
"""Prints the offset table of docs/results/models.md from the committed runs: for each d and each
[model] choice, the three seeds' angles beside the same fills' baseline at the same step (the
fidelity map's reference runs at 0.25 T_R, its dt0.4 runs at 0.4 T_R), the seed-by-seed difference
(mean +- standard error) and the paper's value. Run from anywhere: python3 offset_table.py"""
import json
import os
import statistics

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.dirname(HERE)
BASELINE = {"0.4 T_R": "fidelity/cases/dt0.4_d{d}_s{s}", "0.25 T_R": "fidelity/cases/reference_d{d}_s{s}"}
# (choice, step, case folder patterns): tried in order, the first whose three seeds exist is taken; a
# (pattern, d) entry stands in for that d only.
VARIANTS = [
    ("coulomb_normal_force = elastic", "0.4 T_R", ["models/coulomb_elastic_dt0.4/cases/d{d}_s{s}"]),
    ("coulomb_normal_force = elastic", "0.25 T_R",
     # d = 0: one sphere, so the edem preset's body lever is the sphere lever (the same bits).
     ["models/coulomb_elastic_full/cases/d{d}_s{s}", ("models/edem_full/cases/d0_s{s}", "0")]),
    ("rolling_lever = body", "0.25 T_R",
     # d = 0: the body lever is the sphere lever: the defaults' runs.
     ["models/lever_body_full/cases/d{d}_s{s}", ("fidelity/cases/reference_d0_s{s}", "0")]),
    ("damping_step = end_of_step", "0.25 T_R", ["models/damping_end_of_step/cases/d{d}_s{s}"]),
    ("`--model edem`", "0.4 T_R", ["models/edem_dt0.4/cases/d{d}_s{s}"]),
    ("`--model edem`", "0.25 T_R", ["models/edem_full/cases/d{d}_s{s}"]),
]
PAPER = {"0": "6.24", "3.8": "16.69 (fit)", "7.6": "21.51"}


def alpha(pattern, d, s):
    path = os.path.join(RESULTS, pattern.format(d=d, s=s), "result.json")
    if not os.path.exists(path):
        return None
    result = json.load(open(path))
    return None if result.get("failed") else result["alpha_deg"]


def seeds(patterns, d):
    for pattern in patterns:
        if isinstance(pattern, tuple):
            if pattern[1] != d:
                continue
            pattern = pattern[0]
        values = [alpha(pattern, d, s) for s in (1, 2, 3)]
        if None not in values:
            return values
    return None


print("| d [mm] | choice | step | baseline, seeds 1-3 [deg] | mean | with the choice | mean | choice - baseline | paper |")
print("| ---: | --- | --- | --- | ---: | --- | ---: | ---: | ---: |")
for d in ("0", "3.8", "7.6"):
    for name, step, patterns in VARIANTS:
        base, with_choice = seeds([BASELINE[step]], d), seeds(patterns, d)
        if base is None or with_choice is None:
            print(f"| {d} | {name} | {step} | | | not run | | | {PAPER[d]} |")
            continue
        diff = [v - b for v, b in zip(with_choice, base)]
        se = statistics.stdev(diff) / len(diff) ** 0.5
        fmt = lambda xs: ", ".join(f"{x:.2f}" for x in xs)
        print(f"| {d} | {name} | {step} | {fmt(base)} | {statistics.mean(base):.2f} | {fmt(with_choice)} | "
              f"{statistics.mean(with_choice):.2f} | {statistics.mean(diff):+.2f} +- {se:.2f} | {PAPER[d]} |")
