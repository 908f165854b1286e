#!/usr/bin/env python3
"""Where the broken bonds outside the failure zones lie, for docs/metrics.md.

A one-off for the paper's two-curved-shanks results folder: it rebuilds the
grid, failed cells and zones of src/metrics/ (1 cm cells, a cell fails at half
its bonds broken, zones are the 4-connected failed cells grown from the cells
within one cell of a tool at its start pose) and prints the broken bonds
outside the zones by region, by distance to a zone, and how the outside
fraction depends on the threshold and connectivity. The tools are the
scenario's two quarter rings (radius 0.30 m, 3 cm thick, about (-/+0.40, 0))
and their posts, 5 mm down at the start pose, hard-coded here. On that folder
it gives the zones' 454 and 409 cells and the 7.7 % of 21,252 bonds that
`soilbin metrics` gives.

    python3 docs/analysis/undisturbed_regions.py RESULTS_DIR
"""
import collections
import csv
import math
import sys


def discs(path):
    return {int(r['id']): (float(r['x_m']), float(r['y_m']), float(r['r_m'])) for r in csv.DictReader(open(path))}


def main(folder):
    initial, final = discs(folder + '/particles_initial.csv'), discs(folder + '/particles_final.csv')
    bonds = [(int(r['i']), int(r['j']), r['failure_mode'], r['failure_time_s'])
             for r in csv.DictReader(open(folder + '/bonds_final.csv'))]
    width = 1.6
    h = width / round(width / 0.01)
    both = list(initial.values()) + list(final.values())
    y_lo = min(p[1] - p[2] for p in both)
    ny = math.ceil((max(p[1] + p[2] for p in both) - y_lo) / h)
    nx = round(width / h)

    def cell(x, y):
        ix, iy = math.floor((x + width / 2) / h), math.floor((y - y_lo) / h)
        return (ix, iy) if 0 <= ix < nx and 0 <= iy < ny else None

    def centre(c):
        return (-width / 2 + (c[0] + 0.5) * h, y_lo + (c[1] + 0.5) * h)

    total, broken, where = collections.Counter(), collections.Counter(), []
    for i, j, mode, t in bonds:
        x, y = 0.5 * (initial[i][0] + initial[j][0]), 0.5 * (initial[i][1] + initial[j][1])
        c = cell(x, y)
        total[c] += 1
        broken[c] += mode != 'none'
        where.append((x, y, mode != 'none', t, c))

    def near_tool(p, side):  # side -1: the left shank, +1: the right one
        dx, dy = p[0] - side * 0.4, p[1] + 0.005
        if dy <= 0 and side * dx >= 0 and 0.285 - h <= math.hypot(dx, dy) <= 0.315 + h:
            return True
        return abs(p[0] - side * 0.7) <= 0.015 + h and -0.005 - h <= p[1] <= 0.075 + h

    def zones(threshold, eight):
        failed = {c for c in total if c and broken[c] > 0 and broken[c] >= threshold * total[c]}
        steps = [(1, 0), (-1, 0), (0, 1), (0, -1)] + ([(1, 1), (1, -1), (-1, 1), (-1, -1)] if eight else [])
        out = []
        for side in (-1, 1):
            zone = {c for c in failed if near_tool(centre(c), side)}
            stack = list(zone)
            while stack:
                c = stack.pop()
                for dx, dy in steps:
                    m = (c[0] + dx, c[1] + dy)
                    if m in failed and m not in zone:
                        zone.add(m)
                        stack.append(m)
            out.append(zone)
        return out, failed

    (left, right), failed = zones(0.5, False)
    in_zone = left | right
    outside = [b for b in where if b[4] not in in_zone]
    out_broken = [b for b in outside if b[2]]
    print('zone cells: left %d, right %d; outside: %d bonds, %d broken (%.4f)'
          % (len(left), len(right), len(outside), len(out_broken), len(out_broken) / len(outside)))

    top = collections.defaultdict(lambda: -math.inf)  # the surface per 1 cm column at bonding time
    for x, y, r in initial.values():
        k = math.floor((x + width / 2) / h)
        top[k] = max(top[k], y + r)

    def region(b):
        x, y = b[0], b[1]
        if abs(x) > width / 2 - 0.05: return 'within 5 cm of a side wall'
        if y < y_lo + 0.05: return 'within 5 cm of the floor'
        if top[math.floor((x + width / 2) / h)] - y < 0.05: return 'within 5 cm of the surface'
        if y < -0.315: return 'below the tips'
        if abs(x) < 0.4: return 'between the tips, |x| < 0.40 m'
        return 'beyond the tips, |x| > 0.40 m'

    n_all, n_broken = collections.Counter(map(region, outside)), collections.Counter(map(region, out_broken))
    print('%-34s %7s %7s %7s %8s' % ('region (first that applies)', 'bonds', 'broken', 'share', 'of all'))
    for k in n_all:
        print('%-34s %7d %7d %7.3f %7.1f%%' % (k, n_all[k], n_broken[k], n_broken[k] / n_all[k],
                                              100 * n_broken[k] / len(out_broken)))

    def cells_to_zone(c, reach=3):  # Chebyshev distance in cells, up to reach
        for r in range(1, reach + 1):
            if any((c[0] + dx, c[1] + dy) in in_zone for dx in range(-r, r + 1) for dy in range(-r, r + 1)):
                return r
        return None

    print('by distance to a zone (cells; None: farther than 3):',
          sorted(collections.Counter(cells_to_zone(b[4]) for b in out_broken).items(), key=lambda kv: kv[0] or 9))
    print('in failed cells outside the zones: %d; in cells less than half broken: %d'
          % (sum(b[4] in failed for b in out_broken), sum(b[4] not in failed for b in out_broken)))
    print('broken in the first 50 ms: %d' % sum(float(b[3]) < 0.05 for b in out_broken))
    for threshold in (0.5, 0.34, 0.25, 1e-9):
        for eight in (False, True):
            (l, r), _ = zones(threshold, eight)
            rest = [b for b in where if b[4] not in l | r]
            print('threshold %.2f, %d-connected: zone cells %d, %d; outside fraction %.4f'
                  % (threshold, 8 if eight else 4, len(l), len(r), sum(b[2] for b in rest) / len(rest)))


if __name__ == '__main__':
    main(sys.argv[1])
