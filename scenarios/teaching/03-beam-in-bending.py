#!/usr/bin/env python3
"""Writes 03-beam-in-bending.csv: the bonded beam of teaching demo 3.

Eight rows of 7 mm discs on a triangular lattice whose spacing is 1 um less
than a diameter, so that every neighbouring pair overlaps by 1 um and the
special cycle bonds it. Even rows hold 25 discs centred on x = 0, odd rows 24
offset by half a spacing. Run it from this folder: python3 03-beam-in-bending.py
"""
import math

R_M = 0.0035                   # Table 2: d_2 / 2
SPACING_M = 2 * R_M - 1e-6     # 1 um of overlap with each neighbour
ROWS = 8
BOTTOM_Y_M = -0.06             # centres of the bottom row

with open("03-beam-in-bending.csv", "w") as out:
    out.write("# Teaching demo 3: a beam of 196 bonded 7 mm discs, 8 rows on a triangular\n")
    out.write("# lattice of spacing 6.999 mm (1 um of overlap per pair); written by\n")
    out.write("# 03-beam-in-bending.py. Free discs (no prescribed column): they start at rest.\n")
    out.write("x_m,y_m,r_m\n")
    for row in range(ROWS):
        y = BOTTOM_Y_M + row * SPACING_M * math.sqrt(3) / 2
        ks = range(-12, 13) if row % 2 == 0 else range(-12, 12)
        for k in ks:
            x = (k + (0.5 if row % 2 else 0.0)) * SPACING_M
            out.write(f"{x:.12g},{y:.12g},{R_M}\n")
