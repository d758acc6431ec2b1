"""Scenes of the DEM's leave-out checks (tests/dem/test_lean.py, tests/flume/bench_lean.py): the
packing benchmark (cases/bench/packing.toml) with N discs from tools/dem_gen_box.py, the same
places as superquadrics, and the small coupled case's caisson replayed from a hydrostatic record."""
import math
import os
import random
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.normpath(os.path.join(HERE, '..', '..'))
PACKING = os.path.join(SRC, 'cases', 'bench', 'packing.toml')
COUPLED = os.path.join(SRC, 'cases', 'verification', 'coupled_caisson.toml')


def disc_file(out, n):
    """N discs on the packing benchmark's lattice; returns the file and the box width W."""
    subprocess.run(['/usr/bin/python3', os.path.join(SRC, 'tools', 'dem_gen_box.py'), str(n), out], check=True,
                   capture_output=True)
    with open(out) as f:
        width = float(f.readline().split('<x<')[1].split(',')[0])
    return out, width


def superquadric_file(discs, out, exponent=2.0, aspect=0.7, seed=1):
    """The discs as superquadrics at the same centres: a = 0.49 d, b = aspect x a, angles uniform
    (seed); aspect 1 and exponent 2 are circles, the discs' shape through the superquadric code."""
    rng = random.Random(seed)
    with open(discs) as f, open(out, 'w') as o:
        o.write('id,x,y,theta,a,b,n\n')
        for line in f:
            if not line[:1].isdigit():
                continue
            i, x, y, d = line.strip().split(',')
            a = 0.49 * float(d)
            o.write('%s,%s,%s,%.6f,%.6f,%.6f,%g\n' % (i, x, y, rng.uniform(0, 2 * math.pi), a, aspect * a, exponent))
    return out


def packing_command(dem, out, particles, width, steps=100):
    """`dem run` of the packing scene in a box W wide for `steps` steps of 2e-5 s (from the
    lattice: few contacts yet)."""
    return [dem, 'run', PACKING, '--out', out, '--set', 'run.end_time=%g' % (steps * 2e-5), '--set',
            'dem.particles.file=' + particles, '--set', 'dem.wall[0].points=[-1.0, 0.0, %.6f, 0.0]' % (width + 1),
            '--set', 'dem.wall[2].points=[%.6f, -1.0, %.6f, 10.0]' % (width, width)]


def hydrostatic_record(work):
    """A flume.h5 /interface record of still water 0.4 m deep on both faces of the coupled case's
    caisson (x0 3.8, y0 0.1, 0.4 m x 0.4 m), written by make_interface.py."""
    subprocess.run(['/usr/bin/python3', os.path.join(HERE, 'make_interface.py'), work, '--rect', '3.8', '0.1', '0.4',
                    '0.4', '--hydrostatic', '0.4', '0.4', '--times', '0', '1'], check=True, capture_output=True)
    return os.path.join(work, 'flume.h5')


def replay_command(dem, record, out, *sets):
    cmd = [dem, 'run', COUPLED, '--replay', record, '--out', out, '--set', 'run.end_time=0.05']
    for s in sets:
        cmd += ['--set', s]
    return cmd
