#!/usr/bin/python3
"""The metric of one run of a study (`coupler study`, coupler/study.hpp); writes RUN/done.toml.

usage: study_metric.py KIND RUN/ --exit RC --time TIME.txt [--data FILE] [--gauge I] [--window T0 T1]

Called by RUN/job.sh after the solver: RC is the solver's exit status, TIME.txt what bash's `time`
wrote of it (wall, user and system seconds). Kinds (the quantity written as `quantity`):
  dambreak_front      front RMS error against the measured fronts of --data (Martin & Moyce 1952,
                      n^2 = 2, points with T >= 0.8 and Z <= 3.5) at the best shift s in [0, 0.4]:
                      the metric of tools/flume_dambreak.py (README, flume Verification)
  volume              largest |V(t) - V(0)| / V(0) of flume.h5 /diagnostics/volume
  wave_height         mean zero-up-crossing wave height (m) at gauge --gauge of flume.h5
                      /probes/eta in the window --window (default: the second half of the record)
  caisson_slide       the caisson's horizontal displacement x(end) - x(0) (m), dem.h5 /caisson/position
  caisson_settlement  its downward displacement y(0) - y(end) (m)
  caisson_force_range the range max - min of the caisson's vertical non-contact force (N, dem.h5
                      /caisson/force: the flume's pressure force in a coupled run) in the window
                      --window (default: the second half of the record): what an end value does
                      not see, a coupled run's limit cycle (a bouncing caisson's force swings by
                      kN where a settled one's stays within its waves' or the flume's noise)
A run that exited 1 or 2 (failed, refused) gets quantity nan and its solver's last error line as
`message`; a run stopped by a signal (RC > 128) gets no done.toml, so the study runs it again.
"""
import argparse
import json
import math
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import flume_dambreak as fd  # noqa: E402


def front_error(T, Z, data):
    """RMS of (Z(T - s) - Z_MM(T)) / Z_MM(T) over the measured points with T >= 0.8 and Z <= 3.5,
    at the best shift s in [0, 0.4] (steps of 0.005): gate removal makes every simulation lead."""
    ref = [(float(r['T']), float(r['Z'])) for r in fd.rows(data) if float(r['T']) >= 0.8 and float(r['Z']) <= 3.5]
    return min(fd.rms(T, Z, ref, s / 200.0) for s in range(0, 81))


def dambreak_front(run, a):
    T, Z, _ = fd.front_series(os.path.join(run, 'flume.h5'))
    return front_error(T, Z, a.data)


def volume(run, a):
    with h5py.File(os.path.join(run, 'flume.h5'), 'r') as f:
        v = f['/diagnostics/volume'][:]
    return float(np.max(np.abs(v - v[0])) / abs(v[0]))


def zero_up_heights(t, eta):
    """Heights of the waves between zero up-crossings of eta - mean(eta)."""
    e = eta - np.mean(eta)
    up = np.where((e[:-1] < 0) & (e[1:] >= 0))[0]
    return [float(e[i:j + 1].max() - e[i:j + 1].min()) for i, j in zip(up[:-1], up[1:])]


def wave_height(run, a):
    with h5py.File(os.path.join(run, 'flume.h5'), 'r') as f:
        t = f['/probes/time'][:]
        eta = f['/probes/eta'][:, a.gauge]
    t0, t1 = a.window if a.window else (t[-1] / 2, t[-1])
    keep = (t >= t0) & (t <= t1)
    h = zero_up_heights(t[keep], eta[keep])
    if not h:
        raise ValueError('no whole wave at gauge %d in %g-%g s' % (a.gauge, t0, t1))
    return float(np.mean(h))


def caisson(run, component):
    with h5py.File(os.path.join(run, 'dem.h5'), 'r') as f:
        p = f['/caisson/position'][:]
    return float(p[-1, component] - p[0, component])


def caisson_force_range(run, a):
    with h5py.File(os.path.join(run, 'dem.h5'), 'r') as f:
        t = f['/caisson/time'][:]
        fy = f['/caisson/force'][:, 1]
    t0, t1 = a.window if a.window else (t[-1] / 2, t[-1])
    keep = (t >= t0) & (t <= t1)
    if np.count_nonzero(keep) < 2:
        raise ValueError('fewer than 2 samples of /caisson/force in %g-%g s' % (t0, t1))
    return float(fy[keep].max() - fy[keep].min())


KINDS = {
    'dambreak_front': dambreak_front,
    'volume': volume,
    'wave_height': wave_height,
    'caisson_slide': lambda run, a: caisson(run, 0),
    'caisson_settlement': lambda run, a: -caisson(run, 1),
    'caisson_force_range': caisson_force_range,
}


def last_error(run):
    try:
        lines = [l.strip() for l in open(os.path.join(run, 'log.txt'), errors='replace') if l.strip()]
    except OSError:
        return ''
    for l in reversed(lines):
        if 'error' in l or 'failed' in l:
            return l
    return lines[-1] if lines else ''


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('kind', choices=sorted(KINDS))
    ap.add_argument('run')
    ap.add_argument('--exit', type=int, required=True)
    ap.add_argument('--time', required=True)
    ap.add_argument('--data')
    ap.add_argument('--gauge', type=int, default=0)
    ap.add_argument('--window', type=float, nargs=2)
    a = ap.parse_args()
    if a.exit > 128 or a.exit < 0:
        sys.exit('stopped by signal %d: no done.toml, the study reruns it' % (a.exit - 128))
    q, msg = math.nan, ''
    if a.exit == 0:
        try:
            q = KINDS[a.kind](a.run, a)
        except (OSError, KeyError, ValueError, IndexError) as e:
            msg = 'metric %s: %s' % (a.kind, e)
    else:
        msg = last_error(a.run)
    wall, user, system = (float(x) for x in open(a.time).read().split()[-3:])
    # written whole, then renamed: a done.toml is there complete or not at all
    tmp = os.path.join(a.run, 'done.toml.tmp')
    with open(tmp, 'w') as o:
        o.write('exit = %d\nwall_seconds = %.3f\ncpu_seconds = %.3f\nquantity = %s\nmessage = %s\n'
                % (a.exit, wall, user + system, repr(q) if math.isfinite(q) else 'nan', json.dumps(msg)))
    os.replace(tmp, os.path.join(a.run, 'done.toml'))
    print('%s = %s (exit %d, %.2f s)' % (a.kind, q, a.exit, wall))


if __name__ == '__main__':
    main()
