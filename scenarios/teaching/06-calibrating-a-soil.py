#!/usr/bin/env python3
"""Writes 06-calibrating-a-soil.csv: the specimen of teaching demo 6.

A square lattice of 7 mm discs, 6 columns by 12 rows, whose spacing is 1 um
less than a diameter, so that each disc is bonded to the one above it and the
one beside it (the diagonal neighbours are sqrt(2) spacings apart and do not
touch). Run it from this folder: python3 06-calibrating-a-soil.py
"""
R_M = 0.0035                   # Table 2: d_2 / 2
SPACING_M = 2 * R_M - 1e-6     # 1 um of overlap with each neighbour
COLUMNS, ROWS = 6, 12
BOTTOM_Y_M = -0.09             # centres of the bottom row

with open("06-calibrating-a-soil.csv", "w") as out:
    out.write("# Teaching demo 6: a square lattice of 72 bonded 7 mm discs, 6 columns by 12 rows,\n")
    out.write("# spacing 6.999 mm (1 um of overlap per pair); written by 06-calibrating-a-soil.py.\n")
    out.write("x_m,y_m,r_m\n")
    for row in range(ROWS):
        for c in range(COLUMNS):
            x = (c - 0.5 * (COLUMNS - 1)) * SPACING_M
            out.write(f"{x:.12g},{BOTTOM_Y_M + row * SPACING_M:.12g},{R_M}\n")
