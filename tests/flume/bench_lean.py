#!/usr/bin/python3
"""Benchmark (a table, not a timed test; CTest bench_lean, ctest -L bench -V): what leaving out
what a scene does not need saves, in CPU and wall seconds and peak resident memory (wait4's
rusage) of each process.

usage: bench_lean.py BIN_DIR WORK_DIR [FLUME_END=0.1] [DEM_STEPS=500] [REPEATS=3]

Rows:
- the flume: still water in tests/flume/lean_tank.toml at flume.grid.refine = 4 (1200 x 160
  cells) to FLUME_END s; without a porous zone, with the porous crest (lean_tank_porous.toml), and
  with a zone of no effect (porosity 0.999, 1 m stones: what building the porous model for every
  case would cost);
- the DEM: the packing scene with 50,000 discs for DEM_STEPS steps, the same places as circles
  through the superquadric code (a = b = 0.49 d, n = 2: the discs' own shape), and as
  superquadrics (b = 0.7 a, n = 2);
- `dem run --replay` of the small coupled case (0.05 s) with its flume grid at refine 1 and 8.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'common'))
sys.path.insert(0, os.path.join(HERE, '..', 'dem'))
from measure import run_measured  # noqa: E402
import lean_scenes  # noqa: E402


def main():
    bin_dir, work = sys.argv[1], sys.argv[2]
    flume_end = float(sys.argv[3]) if len(sys.argv) > 3 else 0.1
    steps = int(sys.argv[4]) if len(sys.argv) > 4 else 500
    repeats = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    os.makedirs(work, exist_ok=True)
    flume, dem = os.path.join(bin_dir, 'flume'), os.path.join(bin_dir, 'dem')
    rows = []

    def row(name, cmd):
        """The best of `repeats` runs (the least CPU time; the wall time of that run)."""
        load = open('/proc/loadavg').read().split()[0]
        best = None
        for _ in range(repeats):
            rc, log, wall, rss, cpu = run_measured(cmd)
            if rc != 0:
                sys.exit('%s failed (exit %d):\n%s' % (name, rc, log))
            if best is None or cpu < best[1]:
                best = (wall, cpu, rss)
        rows.append((name,) + best + (load,))

    def tank(name, case, *sets):
        cmd = [flume, 'run', os.path.join(HERE, case), '--quiet', '--out', os.path.join(work, name + '.h5'),
               '--set', 'flume.grid.refine=4', '--set', 'run.end_time=%g' % flume_end]
        for s in sets:
            cmd += ['--set', s]
        row(name, cmd)

    tank('flume, no porous zone', 'lean_tank.toml')
    tank('flume, porous crest', 'lean_tank_porous.toml')
    tank('flume, a zone of no effect', 'lean_tank_porous.toml', 'flume.porous[0].porosity=0.999',
         'flume.porous[0].diameter=1.0')
    discs, width = lean_scenes.disc_file(os.path.join(work, 'discs.csv'), 50000)
    circles = lean_scenes.superquadric_file(discs, os.path.join(work, 'circles.csv'), aspect=1.0)
    sq = lean_scenes.superquadric_file(discs, os.path.join(work, 'sq.csv'))
    for name, particles in (('DEM, 50,000 discs', discs), ('DEM, the discs as circle superquadrics', circles),
                            ('DEM, 50,000 superquadrics (b = 0.7 a)', sq)):
        row(name, lean_scenes.packing_command(dem, os.path.join(work, 'dem.h5'), particles, width, steps) + ['--quiet'])
    record = lean_scenes.hydrostatic_record(os.path.join(work, 'record'))
    for refine in (1, 8):
        row('dem run --replay, flume grid refine %d' % refine,
            lean_scenes.replay_command(dem, record, os.path.join(work, 'replay.h5'), 'flume.grid.refine=%d' % refine)
            + ['--quiet'])
    print('flume to %g s at 1200 x 160 cells; DEM %d steps; the least CPU of %d runs, its wall; load average at '
          'the start of each row' % (flume_end, steps, repeats))
    print('| scene | CPU s | wall s | peak RSS MiB | load |')
    print('|---|---|---|---|---|')
    for name, wall, cpu, rss, load in rows:
        print('| %s | %.2f | %.2f | %.1f | %s |' % (name, cpu, wall, rss, load))


if __name__ == '__main__':
    main()
