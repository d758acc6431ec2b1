#!/usr/bin/python3
"""Initial state of the DEM packing benchmark: N discs on a square lattice, written as the
particle CSV `id,x,y,d` that dem.particles.file reads.

usage: dem_gen_box.py N OUT.csv [H=0.15] [SEED=12345] [DMIN=0.02] [DMAX=0.03]

Diameters uniform in [DMIN, DMAX]; lattice spacing 0.031 m (1.03 DMAX if larger), each centre
jittered by +-0.5 mm; the box width W = N <pi d^2/4> / (0.82 H), so that the settled bed
(packing fraction about 0.82) is about H deep whatever N is. Columns fill from x = s, rows from
y = s. The first comment line gives the box (floor y = 0, walls x = 0 and x = W). Python's
random.Random(SEED), drawn in the order x-jitter, y-jitter, d per disc, makes the file
reproducible.
"""
import math
import random
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    n, out = int(sys.argv[1]), sys.argv[2]
    h = float(sys.argv[3]) if len(sys.argv) > 3 else 0.15
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else 12345
    dmin = float(sys.argv[5]) if len(sys.argv) > 5 else 0.02
    dmax = float(sys.argv[6]) if len(sys.argv) > 6 else 0.03
    rng = random.Random(seed)
    mean_area = math.pi / 4 * (dmax ** 3 - dmin ** 3) / (3 * (dmax - dmin))
    width = n * mean_area / (0.82 * h)
    s = 0.031 if dmax <= 0.03 else 1.03 * dmax
    ncol = int((width - s) / s)
    with open(out, 'w') as f:
        f.write(f'# box 0<x<{width:.6f}, floor y=0, walls x=0 and x=W\nid,x,y,d\n')
        for i in range(n):
            row, col = divmod(i, ncol)
            x = s * (col + 1) + rng.uniform(-5e-4, 5e-4)
            y = s * (row + 1) + rng.uniform(-5e-4, 5e-4)
            d = rng.uniform(dmin, dmax)
            f.write(f'{i + 1},{x:.6f},{y:.6f},{d:.6f}\n')
    print(f'N={n} W={width:.6f} m rows={(n + ncol - 1) // ncol} cols={ncol}')


if __name__ == '__main__':
    main()
