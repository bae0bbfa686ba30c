#!/usr/bin/env python3
"""Paired comparison of two deployers in an `hdnf compare --csv` file.

For each scenario (area, seed, interference) that both deployers ran, the difference of their
task success; prints the mean difference in points, its standard deviation, how many scenarios
each won, and a two-sided sign-flip permutation p-value (20 000 draws, fixed seed), then the
mean outage slots and the mean stations at the largest area. Standard library only.

Usage: scripts/paired-compare.py [--interference MODE] CSV A B [A2 B2 ...]
Example: scripts/paired-compare.py --interference orthogonal docs/learned_compare.csv hdnf maddpg
"""

import csv
import random
import statistics
import sys


def sign_flip_p(diffs, draws=20000, seed=0):
    rnd = random.Random(seed)
    observed = abs(sum(diffs))
    hits = 0
    for _ in range(draws):
        s = sum(d if rnd.random() < 0.5 else -d for d in diffs)
        if abs(s) >= observed - 1e-12:
            hits += 1
    return (hits + 1) / (draws + 1)


def main(argv):
    mode = None
    if len(argv) > 2 and argv[1] == "--interference":
        mode = argv[2]
        argv = argv[:1] + argv[3:]
    if len(argv) < 4 or len(argv) % 2 != 0:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    rows = [
        r
        for r in csv.DictReader(open(argv[1], newline=""))
        if mode is None or r["interference"] == mode
    ]
    by = {}
    for r in rows:
        key = (r["area_m"], r["seed"], r["interference"])
        by.setdefault(r["deployer"], {})[key] = r
    largest = max((r["area_m"] for r in rows), key=float)
    for a, b in zip(argv[2::2], argv[3::2]):
        if a not in by or b not in by:
            print(f"{argv[1]}: no runs of {a if a not in by else b}", file=sys.stderr)
            return 2
        keys = sorted(set(by[a]) & set(by[b]))
        sa = [float(by[a][k]["success_rate"]) for k in keys]
        sb = [float(by[b][k]["success_rate"]) for k in keys]
        d = [x - y for x, y in zip(sa, sb)]
        oa = statistics.mean(float(by[a][k]["outage_slots"]) for k in keys)
        ob = statistics.mean(float(by[b][k]["outage_slots"]) for k in keys)
        big = [k for k in keys if k[0] == largest]
        ba = statistics.mean(float(by[a][k]["bs_count"]) for k in big) if big else float("nan")
        bb = statistics.mean(float(by[b][k]["bs_count"]) for k in big) if big else float("nan")
        sd = statistics.stdev(d) if len(d) > 1 else 0.0
        print(
            f"{a} vs {b}, {len(keys)} scenarios: success {100 * statistics.mean(sa):.1f} % vs "
            f"{100 * statistics.mean(sb):.1f} % (difference {100 * statistics.mean(d):+.1f} points, "
            f"sd {100 * sd:.1f}; {sum(x > 0 for x in d)} better, {sum(x < 0 for x in d)} worse; "
            f"sign-flip p = {sign_flip_p(d):.4f}); outage slots {oa:.0f} vs {ob:.0f}; "
            f"stations at {largest} m {ba:.1f} vs {bb:.1f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
