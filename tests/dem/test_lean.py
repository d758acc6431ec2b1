#!/usr/bin/python3
"""What a DEM scene does not need is not built (CTest test_dem_lean, label quick).

usage: test_lean.py BIN_DIR WORK_DIR

1. Without superquadrics, no superquadric code: the packing scene (cases/bench/packing.toml) with
   50,000 discs and with superquadrics at the same places (lean_scenes.py), 100 steps each. The
   start-up line `contact kernels: ...` names disc-disc and disc-wall alone and `superquadric
   code: none` for the discs, the five kernels and `50000 superquadrics, their angle caches` for
   the superquadrics. The disc run's peak RSS (wait4) is below the superquadric run's by at least
   half of the superquadric arrays: their shapes (4 doubles and 2 ints each, dem/model.hpp) and
   the contact loop's angle caches (5 doubles each, dem/contact_forces.hpp), 80 B x 50,000 =
   3.8 MiB; bound 1.9 MiB (the candidate lists' warm starts would add more).
2. In `dem run --replay`, nothing of the flume: the small coupled case (a [flume] of 300 x 40
   cells) replayed from a hydrostatic record (make_interface.py) logs the replay and no flume
   start-up line (`constructed: momentum terms`, `grid ... cells`), the same at flume.grid.refine
   = 8 (2400 x 320 = 768,000 cells, which a flume would hold in some 330 MB at 450 B a cell):
   the two replays' peak RSS within 2 MiB of each other; and the dem executable holds no symbol
   of the flume's solver (nm: no `flume::Flume`, `flume::Porous`, `flume::Grid`).
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'common'))
from measure import log_line, run_measured  # noqa: E402
import lean_scenes  # noqa: E402

FAILED = []
N = 50000


def check(ok, what):
    print('%s %s' % ('ok    ' if ok else 'FAILED', what), flush=True)
    if not ok:
        FAILED.append(what)


def measured(name, cmd):
    rc, log, wall, rss, _ = run_measured(cmd)
    print('%s: exit %d, %.2f s wall, peak RSS %.1f MiB' % (name, rc, wall, rss))
    check(rc == 0, '%s runs (exit %d)%s' % (name, rc, '' if rc == 0 else '\n' + log))
    return log, rss


def superquadrics(dem, work):
    discs, width = lean_scenes.disc_file(os.path.join(work, 'discs.csv'), N)
    sq = lean_scenes.superquadric_file(discs, os.path.join(work, 'sq.csv'))
    d_log, d_rss = measured('discs', lean_scenes.packing_command(dem, os.path.join(work, 'discs.h5'), discs, width))
    s_log, s_rss = measured('superquadrics', lean_scenes.packing_command(dem, os.path.join(work, 'sq.h5'), sq, width))
    d_line, s_line = log_line(d_log, 'contact kernels: '), log_line(s_log, 'contact kernels: ')
    print('  ' + d_line + '\n  ' + s_line)
    check(d_line.endswith('contact kernels: disc-disc, disc-wall; superquadric code: none'),
          'discs: the disc kernels alone, no superquadric code')
    check(s_line.endswith('contact kernels: disc-disc, disc-wall, superquadric-disc, superquadric-superquadric, '
                          'superquadric-wall; superquadric code: %d superquadrics, their angle caches' % N),
          'superquadrics: the five kernels and the caches of every superquadric')
    expected = 80 * N / 2**20
    check(s_rss - d_rss > 0.5 * expected, 'the discs peak %.1f MiB below the superquadrics (their arrays %.1f MiB; '
          'bound %.1f)' % (s_rss - d_rss, expected, 0.5 * expected))


def replay(bin_dir, work):
    dem = os.path.join(bin_dir, 'dem')
    record = lean_scenes.hydrostatic_record(os.path.join(work, 'record'))
    logs = {}
    for refine in (1, 8):
        logs[refine] = measured('replay, flume.grid.refine = %d' % refine,
                                lean_scenes.replay_command(dem, record, os.path.join(work, 'replay%d.h5' % refine),
                                                           'flume.grid.refine=%d' % refine))
    for refine, (log, _) in logs.items():
        check('replay %s: ' % record in log, 'refine %d: the replay is logged' % refine)
        check(not log_line(log, 'constructed: momentum terms') and not log_line(log, ' cells ('),
              'refine %d: no flume start-up line in the replay\'s log' % refine)
    diff = abs(logs[8][1] - logs[1][1])
    check(diff < 2.0, 'the replay\'s peak RSS does not see the flume\'s grid: %.2f MiB apart at 12,000 and 768,000 '
          'cells (bound 2 MiB; a flume there: some 330 MB)' % diff)
    symbols = subprocess.run(['nm', '-C', dem], capture_output=True, text=True).stdout
    found = [s for s in ('flume::Flume', 'flume::Porous', 'flume::Grid') if s in symbols]
    check(symbols and not found, 'the dem executable links no flume solver: %s' % (found or 'none found'))


def main():
    bin_dir, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    superquadrics(os.path.join(bin_dir, 'dem'), work)
    replay(bin_dir, work)
    if FAILED:
        print('%d checks failed' % len(FAILED))
        sys.exit(1)


if __name__ == '__main__':
    main()
