#!/usr/bin/env python3
"""Prints the peer table of docs/results/own_grain/README.md from the committed runs: for each fill,
repose's angle (`--model liggghts`) and LIGGGHTS 3.8's, both by repose's pile rule, then each code's
mean and sd over the fills and the difference of the means with its 95% half-width (Welch).
Run from anywhere: python3 peer_table.py"""
import glob
import json
import math
import os
import statistics

from scipy import stats

HERE = os.path.dirname(os.path.abspath(__file__))


def welch(a, b):
    """a's mean - b's, its standard error and the 95% half-width (Welch-Satterthwaite dof)."""
    va, vb = statistics.variance(a) / len(a), statistics.variance(b) / len(b)
    dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    se = math.sqrt(va + vb)
    return statistics.mean(a) - statistics.mean(b), se, stats.t.ppf(0.975, dof) * se, dof


rows, ours, theirs, keys = [], {}, {}, ["alpha_deg", "alpha_fit_deg", "pile_height_m"]
for fill in sorted(glob.glob(os.path.join(HERE, "peer_liggghts", "s*"))):
    r = json.load(open(os.path.join(fill, "repose", "result.json")))
    p = json.load(open(os.path.join(fill, "liggghts", "pile.json")))
    for k in keys:
        ours.setdefault(k, []).append(r[k])
        theirs.setdefault(k, []).append(p[k])
    rows.append(f"| {os.path.basename(fill)[1:]} | {r['alpha_deg']:.2f} | {p['alpha_deg']:.2f} | "
                f"{r['alpha_fit_deg']:.2f} / {p['alpha_fit_deg']:.2f} | {r['pile_height_m']:.4f} / {p['pile_height_m']:.4f} | "
                f"{r['excluded_grains']:,} grains / {p['excluded_grains']:,} spheres |")
print("| fill | repose `--model liggghts` alpha [deg] | LIGGGHTS 3.8 alpha [deg] | fitted surface line, repose / LIGGGHTS [deg] "
      "| pile height, repose / LIGGGHTS [m] | strays, repose / LIGGGHTS |")
print("| ---: | ---: | ---: | ---: | ---: | ---: |")
print("\n".join(rows))
m = {k: (statistics.mean(ours[k]), statistics.stdev(ours[k]), statistics.mean(theirs[k]), statistics.stdev(theirs[k])) for k in keys}
print(f"| mean (sd) | **{m['alpha_deg'][0]:.2f}** ({m['alpha_deg'][1]:.2f}) | **{m['alpha_deg'][2]:.2f}** ({m['alpha_deg'][3]:.2f}) | "
      f"{m['alpha_fit_deg'][0]:.2f} / {m['alpha_fit_deg'][2]:.2f} | {m['pile_height_m'][0]:.4f} / {m['pile_height_m'][2]:.4f} | |")
print()
for k, unit, fmt in [("alpha_deg", "deg", ".2f"), ("alpha_fit_deg", "deg", ".2f"), ("pile_height_m", "m", ".4f")]:
    d, se, half, dof = welch(ours[k], theirs[k])
    print(f"- {k}, repose - LIGGGHTS over {len(ours[k])} fills each: {d:+{fmt}} +- {half:{fmt}} {unit} (95%, Welch, "
          f"{dof:.1f} dof; se {se:{fmt}})")
