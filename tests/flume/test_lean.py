#!/usr/bin/python3
"""A scene without porous cells constructs no porous model (CTest flume_lean, label quick).

usage: test_lean.py BIN_DIR WORK_DIR

Runs tests/flume/lean_tank.toml (still water, no porous zone) and lean_tank_porous.toml (the same
tank over the small coupled case's porous crest) at flume.grid.refine = 4 (1200 x 160 cells) for a
few steps, and checks
- the start-up line `constructed: ...`: the momentum terms in both, named by their dt limits
  (cfl: advection, viscosity, gravity waves: gravity), `porous model: none` without the zone and
  `porous model: 1 zone (van-gent)` with it;
- the peak resident set size of each process (wait4): the run without the zone is smaller by at
  least half of what the porous model holds on this grid. Porous (flume/porous.hpp) keeps beta
  on every x- and y-face and the porosity of every cell, and the predictor two face arrays of the
  terms scaled in the pores: about 5 doubles a cell, 40 B x 192,000 cells = 7.3 MiB (measured
  7.8 MiB); bound 0.75 of it, 5.5 MiB
  (the rest of the flume, some 450 B a cell, is the same in both runs). A porous model built for
  every case would make the two equal and fail this.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
from measure import log_line, run_measured  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FAILED = []


def check(ok, what):
    print('%s %s' % ('ok    ' if ok else 'FAILED', what), flush=True)
    if not ok:
        FAILED.append(what)


def main():
    bin_dir, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    refine = 4
    cells = (300 * refine) * (40 * refine)
    runs = {}
    for name in ('lean_tank', 'lean_tank_porous'):
        rc, log, wall, rss, _ = run_measured([os.path.join(bin_dir, 'flume'), 'run', os.path.join(HERE, name + '.toml'),
                                           '--out', os.path.join(work, name + '.h5'),
                                           '--set', 'flume.grid.refine=%d' % refine])
        line = log_line(log, 'constructed: ')
        print('%s: exit %d, %.2f s wall, peak RSS %.1f MiB\n  %s' % (name, rc, wall, rss, line))
        check(rc == 0, '%s runs (exit %d)%s' % (name, rc, '' if rc == 0 else '\n' + log))
        runs[name] = (line, rss)
    plain, porous = runs['lean_tank'], runs['lean_tank_porous']
    check('constructed: momentum terms cfl, viscosity, gravity waves; porous model: none;' in plain[0],
          'without a zone: the three terms and no porous model')
    check('constructed: momentum terms cfl, viscosity, gravity waves; porous model: 1 zone (van-gent);' in porous[0],
          'with the crest: the three terms and the porous model of its one zone')
    for line in (plain[0], porous[0]):
        check('caisson: none; internal wave source: none; density filter: none' in line,
              'no caisson, no wave source, no density filter in either')
    expected = 5 * 8 * cells / 2**20
    saved = porous[1] - plain[1]
    check(saved > 0.75 * expected,
          'without the zone the peak RSS is smaller by %.1f MiB (the porous model: about %.1f MiB; bound %.1f)'
          % (saved, expected, 0.75 * expected))
    if FAILED:
        print('%d checks failed' % len(FAILED))
        sys.exit(1)


if __name__ == '__main__':
    main()
