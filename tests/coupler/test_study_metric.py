#!/usr/bin/python3
"""The caisson metrics of tools/study_metric.py on records whose answer is known (CTest
test_study_metric, label unit).

usage: test_study_metric.py WORK_DIR

A dem.h5 written here holds /caisson/time (0 to 1 s, 2001 samples), /caisson/position (x = 0.2 t^2,
y = -1e-3 t) and /caisson/force (Fy = 1177 + 300 sin(2 pi 50 t) for t >= 0.5, a settled 1177
before: a limit cycle of 20 ms that starts half-way, 600 N from trough to crest). Expected:
caisson_slide 0.2 m, caisson_settlement 1e-3 m, caisson_force_range 600 N over the default window
(the record's second half) and over [0.5, 1], 0 over [0, 0.4] (the settled part); each to 1e-9
relative (the samples fall on the sine's crests and troughs: 50 Hz sampled every 0.5 ms). A run
that exited 2 gets quantity nan and the log's last error line. Fails if a metric reads the wrong
column, ignores the window, or returns an end value for the range.
"""
import math
import os
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
METRIC = os.path.join(HERE, '..', '..', 'tools', 'study_metric.py')
FAILED = []


def check(what, ok, detail=''):
    print('%s %s %s' % ('ok  ' if ok else 'FAIL', what, detail))
    if not ok:
        FAILED.append(what)


def metric(run, kind, rc=0, extra=()):
    with open(os.path.join(run, 'time.txt'), 'w') as o:
        o.write('1.5 1.2 0.1\n')
    subprocess.run(['/usr/bin/python3', METRIC, kind, run, '--exit', str(rc), '--time',
                    os.path.join(run, 'time.txt')] + list(extra), check=True, capture_output=True)
    done = {}
    for line in open(os.path.join(run, 'done.toml')):
        k, v = line.split(' = ', 1)
        done[k] = v.strip()
    return done


def main():
    work = sys.argv[1]
    run = os.path.join(work, 'run')
    os.makedirs(run, exist_ok=True)
    t = np.linspace(0.0, 1.0, 2001)
    pos = np.stack([0.2 * t * t, -1e-3 * t, 0.0 * t], axis=1)
    fy = np.where(t >= 0.5, 1177.0 + 300.0 * np.sin(2 * math.pi * 50.0 * t + math.pi / 2), 1177.0)
    force = np.stack([0.0 * t, fy, 0.0 * t], axis=1)
    with h5py.File(os.path.join(run, 'dem.h5'), 'w') as f:
        f['/caisson/time'] = t
        f['/caisson/position'] = pos
        f['/caisson/force'] = force
    expect = [('caisson_slide', (), 0.2), ('caisson_settlement', (), 1e-3),
              ('caisson_force_range', (), 600.0), ('caisson_force_range', ('--window', '0.5', '1'), 600.0)]
    for kind, extra, want in expect:
        q = float(metric(run, kind, extra=extra)['quantity'])
        check('%s %s' % (kind, ' '.join(extra)), abs(q - want) <= 1e-9 * want, '%.12g (expected %g)' % (q, want))
    q = float(metric(run, 'caisson_force_range', extra=('--window', '0', '0.4'))['quantity'])
    check('caisson_force_range over the settled part', abs(q) < 1e-9, '%.3g (expected 0)' % q)
    with open(os.path.join(run, 'log.txt'), 'w') as o:
        o.write('[dem] start\nerror: case.toml:3: dem.dt = 0.5: out of range\n')
    d = metric(run, 'caisson_force_range', rc=2)
    check('a refused run', d['quantity'] == 'nan' and 'out of range' in d['message'], str(d))
    if FAILED:
        sys.exit('failed: ' + ', '.join(FAILED))


if __name__ == '__main__':
    main()
