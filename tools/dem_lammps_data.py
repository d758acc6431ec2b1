#!/usr/bin/python3
"""The discs of a packing-benchmark CSV (`id,x,y,d`, tools/dem_gen_box.py) as a LAMMPS data
file (atom_style sphere: id type diameter density x y z; density 2650), for the side-by-side
timings of tests/dem/bench_packing.sh and tests/dem/bench_superquadric.sh.

usage: dem_lammps_data.py DISCS.csv OUT.data WIDTH
"""
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    rows = [l.strip().split(',') for l in open(sys.argv[1]) if l[0].isdigit()]
    with open(sys.argv[2], 'w') as f:
        f.write(f'packing benchmark\n\n{len(rows)} atoms\n1 atom types\n\n0 {sys.argv[3]} xlo xhi\n'
                '-0.1 10.0 ylo yhi\n-0.05 0.05 zlo zhi\n\nAtoms # sphere\n\n')
        for i, x, y, d in rows:
            f.write(f'{i} 1 {d} 2650 {x} {y} 0\n')


if __name__ == '__main__':
    main()
