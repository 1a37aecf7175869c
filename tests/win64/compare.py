"""Largest difference between two runs of tests/win64/host.c, relative to each
output's largest magnitude in the first run: prints `DIFF STEP OUTPUT`.

    python3 compare.py RUN_A.txt RUN_B.txt NAMES.txt

NAMES.txt holds the outputs' names, one a line, in the host's column order.
Both runs must hold the same steps (2000 first-run steps, 1000 replayed) with
the same number of columns; an output that is zero throughout the first run and
not in the second counts as an infinite difference.
"""

import sys


def read(path):
    rows = {}
    for line in open(path, encoding="ascii"):
        fields = line.split()
        rows[(fields[0], int(fields[1]))] = [float(x) for x in fields[2:]]
    return rows


a, b = read(sys.argv[1]), read(sys.argv[2])
names = ["time"] + open(sys.argv[3], encoding="utf-8").read().split()
if len(a) != 3000:
    sys.exit(f"{sys.argv[1]}: {len(a)} rows, expected 2000 steps and 1000 replayed")
if a.keys() != b.keys():
    sys.exit(f"{sys.argv[1]} and {sys.argv[2]} hold different steps")
if any(len(r) != len(names) for r in list(a.values()) + list(b.values())):
    sys.exit(f"rows without {len(names)} columns (time and the outputs of {sys.argv[3]})")
scale = [max(abs(r[i]) for r in a.values()) for i in range(len(names))]
worst, where = 0.0, ("-", "-")
for key, ra in a.items():
    for i, (x, y) in enumerate(zip(ra, b[key])):
        if x != y:
            d = abs(x - y) / scale[i] if scale[i] > 0 else float("inf")
            if d > worst:
                worst, where = d, (f"{key[0]}{key[1]}", names[i])
print(f"{worst:.3g} {where[0]} {where[1]}")
