"""Reads what `export` writes for a packing (docs/export.md) with Python's csv module
alone, and prints the number of grains, the mean number of contacts per mobile grain Z
(bottom contacts included, as packing.h5's microstructure/z_all), the largest contact
force and the downward force the grains exert on the fixed bottom line (at equilibrium,
their weight).

usage: python3 docs/examples/read_export.py FOLDER   (FOLDER holds grains.csv, contacts.csv)
"""
import csv
import sys
from pathlib import Path

folder = Path(sys.argv[1])
with open(folder / "grains.csv", newline="") as f:
    grains = {int(row["id"]): row for row in csv.DictReader(f)}
with open(folder / "contacts.csv", newline="") as f:
    contacts = list(csv.DictReader(f))

fixed = {i for i, g in grains.items() if g["fixed"] == "1"}
mobile = len(grains) - len(fixed)
ends = 0  # contact ends on mobile grains
push_down = 0.0  # downward force on the bottom line
for c in contacts:
    i, j = int(c["i"]), int(c["j"])
    ends += (i not in fixed) + (j not in fixed)
    # the force of the contact on j is f_n n + f_t t, t = (-n_y, n_x); on i the opposite
    nx, ny = float(c["normal_x"]), float(c["normal_y"])
    fy_on_j = float(c["f_n"]) * ny + float(c["f_t"]) * nx
    if i in fixed:
        push_down += fy_on_j  # the bottom grain i feels -fy_on_j upward
    if j in fixed:
        push_down -= fy_on_j

print(f"grains {len(grains)} ({mobile} mobile), contacts {len(contacts)}")
print(f"Z {ends / mobile:.6f}")
print(f"largest f_n {max(float(c['f_n']) for c in contacts):.6g}")
print(f"downward force on the bottom {push_down:.6g}")
