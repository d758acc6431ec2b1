#!/usr/bin/python3
"""Right- and left-going wave heights along a gauge array: one line per flume.h5, and a plot.

usage: split_along.py FILE.h5 [FILE.h5 ...] --period T --depth h [--window t0 t1] [--group 13]
                      [--labels A B ...] [--target H] [--plot out.png]

Each gauge's record over the window (default: the last 10 s) gives its first harmonic at the
period; consecutive groups of --group gauges are split into a right-going and a left-going linear
wave of the same frequency, wavenumber from linear dispersion (least squares, waves_analysis.split).
Prints, per file, the heights of the first, middle and last group, and the right-going wave's change
from the first group to the last; --plot draws both heights against the group's centre. Exit 2 on
bad input.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import waves_analysis as wa  # noqa: E402


def fail(message):
    print(f'split_along.py: error: {message}', file=sys.stderr)
    sys.exit(2)


def along(name, period, depth, window, group):
    """(x centres, right-going heights, left-going heights) of one file's gauge groups."""
    try:
        t, eta, x = wa.gauge_records(name)
    except ValueError as e:
        fail(str(e))
    t0, t1 = window if window else (t[-1] - 10.0, t[-1])
    m = (t >= t0) & (t <= t1)
    if m.sum() < 10 or t1 - t0 < period:
        fail(f'{name}: the window {t0:g}-{t1:g} s holds less than a period of records')
    if len(x) < group:
        fail(f'{name}: {len(x)} gauges, fewer than --group {group}')
    w = 2 * math.pi / period
    tt = t[m]
    A = np.column_stack([np.cos(w * tt), np.sin(w * tt), np.ones_like(tt)])
    c = np.linalg.lstsq(A, eta[m], rcond=None)[0]
    C = c[0] - 1j * c[1]  # eta = Re(C e^{i w t})
    k = wa.wavenumber(w, depth)
    xs, hr, hl = [], [], []
    for i0 in range(0, len(x) - group + 1, group):
        sel = slice(i0, i0 + group)
        M = np.column_stack([np.exp(-1j * k * x[sel]), np.exp(1j * k * x[sel])])
        ab = np.linalg.lstsq(M, C[sel], rcond=None)[0]
        xs.append(x[sel].mean())
        hr.append(2 * abs(ab[0]))
        hl.append(2 * abs(ab[1]))
    return np.array(xs), np.array(hr), np.array(hl)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('files', nargs='+')
    ap.add_argument('--period', type=float, required=True)
    ap.add_argument('--depth', type=float, required=True)
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--group', type=int, default=13)
    ap.add_argument('--labels', nargs='+')
    ap.add_argument('--target', type=float)
    ap.add_argument('--plot')
    a = ap.parse_args()
    if not (a.period > 0 and a.depth > 0 and a.group >= 2):
        fail('--period and --depth must be > 0, --group at least 2')
    labels = a.labels or a.files
    if len(labels) != len(a.files):
        fail('--labels: one per file')
    rows = []
    for name, label in zip(a.files, labels):
        xs, hr, hl = along(name, a.period, a.depth, a.window, a.group)
        rows.append((label, xs, hr, hl))
        mid = len(xs) // 2
        print(f'{label}: right-going {hr[0]:.5f} / {hr[mid]:.5f} / {hr[-1]:.5f} m at x {xs[0]:.2f} / {xs[mid]:.2f} / '
              f'{xs[-1]:.2f} m ({100 * (hr[-1] / hr[0] - 1):+.2f} %), left-going {hl[0]:.5f} / {hl[mid]:.5f} / '
              f'{hl[-1]:.5f} m, left / right at the first group {hl[0] / hr[0]:.3f}')
    if a.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4.2))
        for n, (label, xs, hr, hl) in enumerate(rows):
            col = f'C{n}'
            ax.plot(xs, 1000 * hr, '-o', color=col, ms=3, label=f'{label}: right-going')
            ax.plot(xs, 1000 * hl, '--s', color=col, ms=3, label=f'{label}: left-going')
        if a.target:
            ax.axhline(1000 * a.target, color='k', lw=0.8, ls=':', label='target')
        ax.set_xlabel('x (m), centre of the gauge group')
        ax.set_ylabel('wave height (mm)')
        wa.finish_figure(fig, ax, 'Right- and left-going heights along the tank', a.plot)


if __name__ == '__main__':
    main()
