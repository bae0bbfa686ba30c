#!/usr/bin/env python3
"""The stations table of docs/RESULTS.md: per configuration and deployer, the mean stations under
both pruning rules, the mean lower bound, their ratio, the share of `max_bs`, the success rate and
the outage slots, from two `hdnf compare --csv` files (orthogonal rows only).

Usage: python3 scripts/station-table.py END_TO_END.csv PAPER.csv [DEPLOYER ...]
       (default deployers: every one in both files but `grid`)
"""
import collections
import csv
import sys


def load(path):
    runs = collections.defaultdict(list)
    for r in csv.DictReader(open(path)):
        if r["interference"] == "orthogonal":
            runs[(int(float(r["area_m"])), int(r["max_bs"]), r["deployer"])].append(r)
    return runs


def mean(rows, key):
    return sum(float(r[key]) for r in rows) / len(rows)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    e2e, paper = load(sys.argv[1]), load(sys.argv[2])
    wanted = set(sys.argv[3:])
    print("| area (m) | max_bs | deployer | stations, `end_to_end` | stations, `paper` | lower bound "
          "| stations / bound | share of `max_bs` | success rate (`end_to_end` / `paper`) "
          "| outage slots (`end_to_end` / `paper`) |")
    print("|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for key in sorted(e2e):
        area, max_bs, dep = key
        if key not in paper or (wanted and dep not in wanted) or (not wanted and dep == "grid"):
            continue
        r, q = e2e[key], paper[key]
        bs, lb = mean(r, "bs_count"), mean(r, "lower_bound")
        print(f"| {area} | {max_bs} | {dep} | {bs:.1f} | {mean(q, 'bs_count'):.1f} | {lb:.1f} "
              f"| {bs / lb:.2f} | {bs / max_bs * 100:.0f} % "
              f"| {mean(r, 'success_rate'):.3f} / {mean(q, 'success_rate'):.3f} "
              f"| {mean(r, 'outage_slots'):.1f} / {mean(q, 'outage_slots'):.1f} |")


if __name__ == "__main__":
    main()
