#!/usr/bin/python3
"""Stones for the poured heap of cases/verification/superquadric_heap.toml: N stones on a
lattice above the floor, written as the particle CSV that dem.particles.file reads.

usage: dem_gen_heap.py N OUT.csv [--discs] [--n 4] [--aspect 0.7] [--seed 7] [--y0 0.03]

Superquadrics (header id,x,y,theta,a,b,n): a uniform in 8-12 mm, b = aspect a, exponent n, angle
uniform in [0, 2 pi). With --discs (header id,x,y,d): discs of the same areas (d = 2 sqrt(A/pi),
A the superquadric's exact area, REFERENCES 6.4), at the same places, so that both heaps hold the
same mass. Lattice: 12 columns 26 mm apart (x from -0.143 to 0.143 m), rows 26 mm apart from
y = y0, +-1 mm jitter. Python's random.Random(seed), drawn in the order a, theta, x-jitter,
y-jitter per stone, makes the file reproducible.
"""
import argparse
import math
import random


def area(a, b, n):
    return 4 * a * b * math.gamma(1 + 1 / n) ** 2 / math.gamma(1 + 2 / n)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('N', type=int)
    ap.add_argument('out')
    ap.add_argument('--discs', action='store_true')
    ap.add_argument('--n', type=float, default=4.0)
    ap.add_argument('--aspect', type=float, default=0.7)
    ap.add_argument('--seed', type=int, default=7)
    ap.add_argument('--y0', type=float, default=0.03)
    o = ap.parse_args()
    rng = random.Random(o.seed)
    cols, s = 12, 0.026
    with open(o.out, 'w') as f:
        f.write(f'# poured heap: {o.N} stones, n {o.n:g}, b/a {o.aspect:g}, seed {o.seed}'
                f'{", as discs of the same areas" if o.discs else ""}\n')
        f.write('id,x,y,d\n' if o.discs else 'id,x,y,theta,a,b,n\n')
        for i in range(o.N):
            a = rng.uniform(0.008, 0.012)
            b = o.aspect * a
            theta = rng.uniform(0.0, 2 * math.pi)
            row, col = divmod(i, cols)
            x = s * (col - (cols - 1) / 2) + rng.uniform(-1e-3, 1e-3)
            y = o.y0 + s * row + rng.uniform(-1e-3, 1e-3)
            if o.discs:
                f.write(f'{i + 1},{x:.6f},{y:.6f},{2 * math.sqrt(area(a, b, o.n) / math.pi):.6f}\n')
            else:
                f.write(f'{i + 1},{x:.6f},{y:.6f},{theta:.6f},{a:.6f},{b:.6f},{o.n:g}\n')


if __name__ == '__main__':
    main()
